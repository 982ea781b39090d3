#include "core/robot/robot.hpp"

#include <fmt/format.h>

#include <cmath>
#include <optional>
#include <stdexcept>
#include <utility>

#include "core/cable/cable_law.hpp"
#include "core/robot/frame.hpp"

namespace cdpr::core {

double CableSpec::area() const { return M_PI * diameter * diameter / 4.0; }

namespace {

void require_positive(const char* field, double value) {
  if (!std::isfinite(value) || value <= 0.0) {
    throw std::invalid_argument(fmt::format("{} = {} must be finite and > 0", field, value));
  }
}

void require_finite_point(const std::string& field, const Vec3& v) {
  for (int k = 0; k < 3; ++k) {
    if (!std::isfinite(v[k])) {
      throw std::invalid_argument(
          fmt::format("{} = ({}, {}, {}) has a non-finite coordinate", field, v.x(), v.y(), v.z()));
    }
  }
}

}  // namespace

namespace {

constexpr double kVerticalTolerance = 1e-9;  // m
constexpr double kMaxLengthOffset = 1.0;      // m: an encoder's zero, not a different cable

constexpr double kAxisTolerance = 1e-9;  // |a| - 1

// Each axis a unit vector (one per cable, when given).
void validate_axes(const Robot& robot) {
  if (robot.pulley_axes.empty()) return;
  if (robot.pulley_axes.size() != robot.pulleys.size()) {
    throw std::invalid_argument(fmt::format("axes has {} axes for {} cables: give one per cable",
                                            robot.pulley_axes.size(), robot.pulleys.size()));
  }
  for (std::size_t i = 0; i < robot.pulley_axes.size(); ++i) {
    const Vec3& a = robot.pulley_axes[i];
    require_finite_point(fmt::format("axes[{}]", i), a);
    if (std::abs(a.norm() - 1.0) > kAxisTolerance) {
      throw std::invalid_argument(fmt::format(
          "axes[{}] = ({}, {}, {}) of cable {} has length {}: it must be a unit vector (within {})", i, a.x(),
          a.y(), a.z(), i + 1, a.norm(), kAxisTolerance));
    }
  }
}

// Every winch on its pulley's swivel axis, behind the pulley (C = A - l a, l > 0), and no two
// pulleys at one point.
void validate_geometry(const Robot& robot) {
  const int m = robot.cable_count();
  validate_axes(robot);
  for (int i = 0; i < m; ++i) {
    const Vec3& a = robot.pulleys[i];
    const Vec3& c = robot.winches[i];
    require_finite_point(fmt::format("pulleys[{}]", i), a);
    require_finite_point(fmt::format("winches[{}]", i), c);
    const Vec3 axis = robot.axis(i);
    const Vec3 behind = a - c;
    const double off_axis = robot.mount(i).vertical ? std::hypot(behind.x(), behind.y())
                                                    : (behind - behind.dot(axis) * axis).norm();
    if (off_axis > kVerticalTolerance) {
      const std::string line = robot.mount(i).vertical ? std::string("the vertical")
                                                       : fmt::format("the swivel axis ({}, {}, {})", axis.x(), axis.y(), axis.z());
      throw std::invalid_argument(fmt::format(
          "winches[{}] = ({}, {}, {}) is {} m off {} through pulleys[{}] = ({}, {}, {}) of cable {}; it must lie on it "
          "(limit {} m)",
          i, c.x(), c.y(), c.z(), off_axis, line, i, a.x(), a.y(), a.z(), i + 1, kVerticalTolerance));
    }
    if (!(behind.dot(axis) > 0.0)) {
      throw std::invalid_argument(robot.mount(i).vertical
                                      ? fmt::format("winches[{}] z = {} m must be below pulleys[{}] z = {} m", i, c.z(), i, a.z())
                                      : fmt::format("winches[{}] of cable {} must lie behind pulleys[{}] on its axis "
                                                    "(C = A - l a with l > 0); it is {} m in front",
                                                    i, i + 1, i, -behind.dot(axis)));
    }
  }
  for (int i = 0; i < m; ++i) {
    for (int j = i + 1; j < m; ++j) {
      if ((robot.pulleys[i] - robot.pulleys[j]).norm() < kVerticalTolerance) {
        const Vec3& a = robot.pulleys[i];
        throw std::invalid_argument(fmt::format("pulleys[{}] and pulleys[{}] stand at one point, ({}, {}, {}) (within {} m): "
                                                "two pulleys cannot share it", i, j, a.x(), a.y(), a.z(), kVerticalTolerance));
      }
    }
  }
}

// Refuses a law that stops increasing before T_a (MODEL.md §10), for every cable's E1.
void validate_cable_law(const Robot& robot) {
  const double E2 = robot.cable.law_e2, E3 = robot.cable.law_e3;
  if (!std::isfinite(E2) || !std::isfinite(E3)) {
    throw std::invalid_argument(fmt::format("cable.law_e2 = {} Pa and cable.law_e3 = {} Pa must be finite", E2, E3));
  }
  for (int i = 0; i < robot.cable_count(); ++i) {
    const double E1 = robot.young_modulus(i);
    const std::optional<double> turn = turning_strain(E1, E2, E3);
    if (!turn) continue;
    const double t = robot.cable_law(i).tension(*turn);
    if (t > robot.cable.max_tension) continue;
    throw std::invalid_argument(fmt::format(
        "cable {}: the law t = S (E1 e + E2 e^2 + E3 e^3) with E1 = {:g} Pa, E2 = {:g} Pa, E3 = {:g} Pa stops "
        "increasing at strain e = {:.6g} (t = {:.6g} N), below T_a = {:g} N: it must increase up to T_a (MODEL.md §10)",
        i + 1, E1, E2, E3, *turn, t, robot.cable.max_tension));
  }
}

void validate_loads_and_cables(const Robot& robot) {
  require_positive("platform_mass", robot.platform_mass);
  require_positive("gravity", robot.gravity);
  require_positive("cable.young_modulus", robot.cable.young_modulus);
  if (!robot.cable_young_modulus.empty()) {
    if (robot.cable_young_modulus.size() != robot.pulleys.size()) {
      throw std::invalid_argument(fmt::format("cable.young_modulus_per_cable has {} values for {} cables",
                                              robot.cable_young_modulus.size(), robot.pulleys.size()));
    }
    for (std::size_t i = 0; i < robot.cable_young_modulus.size(); ++i) {
      require_positive(fmt::format("cable.young_modulus[{}]", i + 1).c_str(), robot.cable_young_modulus[i]);
    }
  }
  if (!robot.cable_length_offset.empty()) {
    if (robot.cable_length_offset.size() != robot.pulleys.size()) {
      throw std::invalid_argument(fmt::format("cable.length_offset_per_cable has {} values for {} cables",
                                              robot.cable_length_offset.size(), robot.pulleys.size()));
    }
    for (std::size_t i = 0; i < robot.cable_length_offset.size(); ++i) {
      const double d = robot.cable_length_offset[i];
      if (!std::isfinite(d) || std::abs(d) > kMaxLengthOffset) {
        throw std::invalid_argument(fmt::format("cables[{}].length_offset = {} m must be finite and within +-{} m", i + 1, d,
                                                kMaxLengthOffset));
      }
    }
  }
  require_positive("cable.diameter", robot.cable.diameter);
  require_positive("cable.max_tension", robot.cable.max_tension);
  if (!std::isfinite(robot.cable.min_tension) || robot.cable.min_tension < 0.0 ||
      !(robot.cable.min_tension < robot.cable.max_tension)) {
    throw std::invalid_argument(fmt::format("cable.min_tension = {} N must be finite, >= 0 and below cable.max_tension = {} N",
                                            robot.cable.min_tension, robot.cable.max_tension));
  }
  if (!std::isfinite(robot.cable.linear_mass) || robot.cable.linear_mass < 0.0) {
    throw std::invalid_argument(fmt::format("cable.linear_mass = {} kg/m must be finite and >= 0", robot.cable.linear_mass));
  }
  validate_cable_law(robot);
}

// The lowest pulley, and the ceiling: the robot's, or the lowest pulley.
std::pair<double, double> lowest_pulley_and_ceiling(const Robot& robot) {
  double lowest = robot.pulleys.front().z(), highest = lowest;
  for (const Vec3& a : robot.pulleys) lowest = std::min(lowest, a.z()), highest = std::max(highest, a.z());
  if (robot.ceiling && (!std::isfinite(*robot.ceiling) || *robot.ceiling > highest)) {
    throw std::invalid_argument(
        fmt::format("ceiling = {} m must be finite and at most the highest pulley, {} m", *robot.ceiling, highest));
  }
  return {lowest, robot.ceiling.value_or(lowest)};
}

void validate_floor(const Robot& robot) {
  const auto [lowest_pulley, ceiling] = lowest_pulley_and_ceiling(robot);
  if (!robot.floor) {
    double lowest_winch = robot.winches.front().z();
    for (const Vec3& c : robot.winches) lowest_winch = std::min(lowest_winch, c.z());
    if (!(lowest_winch < ceiling)) {
      throw std::invalid_argument(fmt::format("the frame's floor, the lowest winch at {} m, must be below its ceiling, {} m: "
                                              "give the robot a floor (and a ceiling)", lowest_winch, ceiling));
    }
    return;
  }
  if (!robot.ceiling && (!std::isfinite(*robot.floor) || !(*robot.floor < lowest_pulley))) {
    throw std::invalid_argument(fmt::format("floor = {} m must be finite and below the lowest pulley, {} m",
                                            *robot.floor, lowest_pulley));
  }
  if (!std::isfinite(*robot.floor) || !(*robot.floor < ceiling)) {
    throw std::invalid_argument(fmt::format("floor = {} m must be finite and below the ceiling, {} m", *robot.floor, ceiling));
  }
}

// Each sheave must fit between its swivel point and its winch.
void validate_pulleys(const Robot& robot) {
  validate(robot.pulley);
  if (!robot.cable_pulleys.empty() && robot.cable_pulleys.size() != robot.pulleys.size()) {
    throw std::invalid_argument(fmt::format("pulley gives {} designs for {} cables: give one, or one per cable",
                                            robot.cable_pulleys.size(), robot.pulleys.size()));
  }
  for (int i = 0; i < robot.cable_count(); ++i) {
    const PulleyDesign& pulley = robot.pulley_of(i);
    try {
      validate(pulley);
    } catch (const std::invalid_argument& e) {
      throw std::invalid_argument(fmt::format("pulley of cable {}: {}", i + 1, e.what()));
    }
    const double reach = effective_lever_arm(pulley) + effective_radius(pulley);
    const double height = (robot.pulleys[i] - robot.winches[i]).dot(robot.axis(i));
    if (reach >= height) {
      throw std::invalid_argument(fmt::format(
          "pulley h + r_p = {} m must be smaller than the height of pulleys[{}] above its winch, {} m (along its axis)",
          reach, i, height));
    }
  }
}

// A rigid platform: one finite anchor per cable, the centre of mass near the platform.
void validate_platform(const Robot& robot) {
  if (!robot.rigid_platform()) {
    if (!robot.center_of_mass.isZero(0.0)) {
      throw std::invalid_argument("platform.center_of_mass is set on a point mass: give the platform's anchors too");
    }
    return;
  }
  if (robot.anchors.size() != robot.pulleys.size()) {
    throw std::invalid_argument(fmt::format("platform.anchors has {} anchors for {} cables: give one per cable",
                                            robot.anchors.size(), robot.pulleys.size()));
  }
  for (std::size_t i = 0; i < robot.anchors.size(); ++i) {
    require_finite_point(fmt::format("platform.anchors[{}]", i + 1), robot.anchors[i]);
  }
  require_finite_point("platform.center_of_mass", robot.center_of_mass);
  constexpr double kMaxCentreOfMass = 10.0;  // m from P: beyond, a typo rather than a platform
  if (robot.center_of_mass.norm() > kMaxCentreOfMass) {
    const Vec3& c = robot.center_of_mass;
    throw std::invalid_argument(fmt::format("platform.center_of_mass = ({}, {}, {}) is {} m from P: it must be within {} m",
                                            c.x(), c.y(), c.z(), c.norm(), kMaxCentreOfMass));
  }
}

}  // namespace

CableLaw Robot::cable_law(int i, bool elastic) const {
  if (!elastic) return CableLaw();
  const double S = cable.area();
  return CableLaw(axial_stiffness(i), cable.law_e2 * S, cable.law_e3 * S);
}

std::string describe_cable_law(const Robot& robot) {
  if (!robot.cable.polynomial_law()) return "linear";
  return fmt::format("polynomial E2 = {:g} Pa, E3 = {:g} Pa", robot.cable.law_e2, robot.cable.law_e3);
}


void validate(const Robot& robot) {
  const int m = robot.cable_count();
  if (m < 3) {
    throw std::invalid_argument(
        fmt::format("robot \"{}\" has {} cables; at least 3 are needed for 3 DOF", robot.name, m));
  }
  if (robot.winches.size() != robot.pulleys.size()) {
    throw std::invalid_argument(fmt::format("robot \"{}\" has {} pulleys but {} winches",
                                            robot.name, robot.pulleys.size(),
                                            robot.winches.size()));
  }
  validate_geometry(robot);
  validate_loads_and_cables(robot);
  validate_floor(robot);
  validate_pulleys(robot);
  validate_platform(robot);
}

double envelope_volume(const Robot& robot) { return Frame(robot).volume(); }

bool inside_frame(const Robot& robot, const Vec3& p) { return Frame(robot).contains(p); }

void require_inside_frame(const Robot& robot, const Vec3& p) { Frame(robot).require(p); }

}  // namespace cdpr::core
