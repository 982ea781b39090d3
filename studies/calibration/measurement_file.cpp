#include "studies/calibration/measurement_file.hpp"

#include <fmt/format.h>
#include <fmt/os.h>
#include <fmt/ranges.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <optional>
#include <stdexcept>

#include "core/robot/frame.hpp"
#include "core/math/rotation.hpp"
#include "studies/compensation/command_execution.hpp"
#include "studies/numeric_csv.hpp"

namespace cdpr::studies {

namespace {

// The L0_i columns: none, or exactly L0_1..L0_m.
std::vector<std::size_t> length_columns(const NumericTable& t, int cables) {
  std::vector<std::size_t> columns;
  for (int i = 1; i <= cables; ++i) {
    const int c = t.find(fmt::format("L0_{}", i));
    if (c >= 0) columns.push_back(static_cast<std::size_t>(c));
  }
  if (t.find(fmt::format("L0_{}", cables + 1)) >= 0) {
    throw std::invalid_argument(fmt::format("{}: column L0_{}, but the robot has {} cables", t.source, cables + 1, cables));
  }
  if (!columns.empty() && columns.size() != static_cast<std::size_t>(cables)) {
    for (int i = 1; i <= cables; ++i) t.require(fmt::format("L0_{}", i));  // names the first missing one
  }
  return columns;
}

core::Vec3 vec_at(const std::vector<double>& row, std::size_t x, std::size_t y, std::size_t z) {
  return {row[x], row[y], row[z]};
}

void require_inside(const core::Frame& frame, const core::Vec3& p, const std::string& where) {
  try {
    frame.require(p);
  } catch (const std::invalid_argument& e) {
    throw std::invalid_argument(fmt::format("{}: {}", where, e.what()));
  }
}

}  // namespace

namespace {

// The roll,pitch,yaw columns: all three or none; on a rigid platform only.
std::optional<std::array<std::size_t, 3>> orientation_columns(const NumericTable& t, const core::Robot& nominal) {
  const int roll = t.find("roll"), pitch = t.find("pitch"), yaw = t.find("yaw");
  if (roll < 0 && pitch < 0 && yaw < 0) {
    if (t.find("sigma_rot") >= 0) throw std::invalid_argument(fmt::format("{}: a sigma_rot column without roll,pitch,yaw", t.source));
    return std::nullopt;
  }
  if (roll < 0 || pitch < 0 || yaw < 0) {
    throw std::invalid_argument(fmt::format("{}: roll, pitch and yaw go together (columns: {})", t.source, fmt::join(t.columns, ",")));
  }
  if (!nominal.rigid_platform()) {
    throw std::invalid_argument(fmt::format("{}: roll,pitch,yaw columns, but the robot's platform is a point mass (it has no "
                                            "orientation)", t.source));
  }
  return std::array<std::size_t, 3>{t.require("roll"), t.require("pitch"), t.require("yaw")};
}

double positive_sigma(double sigma, const std::string& what, const char* unit) {
  if (!(sigma > 0.0) || !std::isfinite(sigma)) throw std::invalid_argument(fmt::format("{} = {} {} must be finite and > 0", what, sigma, unit));
  return sigma;
}

// Where the file's columns are.
struct MeasurementColumns {
  std::vector<std::size_t> lengths;
  bool desired = false;
  std::array<std::size_t, 3> p_des{}, measured{};
  int sigma = -1, sigma_rotation = -1;
  std::optional<std::array<std::size_t, 3>> rpy;
};

MeasurementColumns measurement_columns(const NumericTable& t, const core::Robot& nominal, bool positions_only) {
  MeasurementColumns c;
  c.lengths = length_columns(t, nominal.cable_count());
  c.desired = t.find("x_des") >= 0 || c.lengths.empty();
  if (c.desired) {
    if (c.lengths.empty() && t.find("x_des") < 0) {
      throw std::invalid_argument(fmt::format("{}: needs x_des,y_des,z_des (the desired poses) or L0_1..L0_{} (the commanded "
                                              "lengths); columns: {}", t.source, nominal.cable_count(), fmt::join(t.columns, ",")));
    }
    c.p_des = {t.require("x_des"), t.require("y_des"), t.require("z_des")};
  }
  c.measured = {t.require("x"), t.require("y"), t.require("z")};
  c.sigma = t.find("sigma");
  if (!positions_only) c.rpy = orientation_columns(t, nominal);
  c.sigma_rotation = t.find("sigma_rot");
  return c;
}

core::Vec3 vec_at(const std::vector<double>& row, const std::array<std::size_t, 3>& c) { return vec_at(row, c[0], c[1], c[2]); }

}  // namespace

std::vector<Measurement> read_measurements(const std::string& path, const core::Robot& nominal,
                                           const core::EvaluationOptions& options, const DefaultSigma& sigma) {
  positive_sigma(sigma.position, "--sigma", "m");
  positive_sigma(sigma.rotation, "--sigma-rotation", "rad");
  const NumericTable t = read_numeric_csv(path);
  const MeasurementColumns c = measurement_columns(t, nominal, sigma.positions_only);
  const core::Frame frame(nominal);
  std::vector<Measurement> out;
  for (std::size_t r = 0; r < t.rows.size(); ++r) {
    const std::vector<double>& row = t.rows[r];
    const std::string where = fmt::format("{}:{}", t.source, t.lines[r]);
    Measurement m;
    m.row = r + 1;
    m.measured = vec_at(row, c.measured);
    m.has_desired = c.desired;
    m.p_des = c.desired ? vec_at(row, c.p_des) : m.measured;
    if (c.desired) require_inside(frame, m.p_des, where + " (x_des,y_des,z_des)");
    require_inside(frame, m.measured, where + " (measured x,y,z)");
    if (c.lengths.empty()) {
      m.commanded = standard_lengths(nominal, m.p_des, options);
    } else {
      for (std::size_t k : c.lengths) m.commanded.push_back(row[k]);
    }
    for (std::size_t i = 0; i < m.commanded.size(); ++i) {
      if (!(m.commanded[i] > 0.0)) throw std::invalid_argument(fmt::format("{}: L0_{} = {} m must be > 0", where, i + 1, m.commanded[i]));
    }
    m.sigma = positive_sigma(c.sigma >= 0 ? row[static_cast<std::size_t>(c.sigma)] : sigma.position, where + ": sigma", "m");
    if (c.rpy) {
      m.has_orientation = true;
      m.rpy = vec_at(row, *c.rpy);
      core::require_valid_rpy(m.rpy, where + ": roll,pitch,yaw");
      const double s = c.sigma_rotation >= 0 ? row[static_cast<std::size_t>(c.sigma_rotation)] : sigma.rotation;
      m.sigma_rotation = positive_sigma(s, where + ": sigma_rot", "rad");
    }
    out.push_back(std::move(m));
  }
  return out;
}

std::vector<core::Vec3> read_desired_poses(const std::string& path) {
  const NumericTable t = read_numeric_csv(path);
  const std::size_t x = t.require("x_des"), y = t.require("y_des"), z = t.require("z_des");
  std::vector<core::Vec3> poses;
  for (const std::vector<double>& row : t.rows) poses.emplace_back(row[x], row[y], row[z]);
  return poses;
}

void write_measurements_csv(const std::string& path, const std::vector<Measurement>& measurements, int cables) {
  const auto oriented = [](const Measurement& m) { return m.has_orientation; };
  const bool orientation = std::any_of(measurements.begin(), measurements.end(), oriented);
  if (orientation && !std::all_of(measurements.begin(), measurements.end(), oriented)) {
    throw std::invalid_argument(fmt::format("{}: some measurements have an orientation and others not", path));
  }
  auto out = fmt::output_file(path);
  out.print("x_des,y_des,z_des");
  for (int i = 1; i <= cables; ++i) out.print(",L0_{}", i);
  out.print(",x,y,z,sigma{}\n", orientation ? ",roll,pitch,yaw,sigma_rot" : "");
  for (const Measurement& r : measurements) {
    out.print("{:.17g},{:.17g},{:.17g}", r.p_des.x(), r.p_des.y(), r.p_des.z());
    for (double L : r.commanded) out.print(",{:.17g}", L);
    out.print(",{:.17g},{:.17g},{:.17g},{:.17g}", r.measured.x(), r.measured.y(), r.measured.z(), r.sigma);
    if (orientation) out.print(",{:.17g},{:.17g},{:.17g},{:.17g}", r.rpy.x(), r.rpy.y(), r.rpy.z(), r.sigma_rotation);
    out.print("\n");
  }
}

}  // namespace cdpr::studies
