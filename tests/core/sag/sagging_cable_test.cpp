// A sagging cable over an SR sheave (core/sag/sagging_cable.hpp): without weight it is MODEL.md
// §3-4's straight elastic cable; with weight the catenary ends at P, leaves the sheave along
// its tangent, and the lengths add up to the unstretched length.
#include <catch2/catch.hpp>

#include <cmath>

#include "core/cable/cable_geometry.hpp"
#include "core/robot/random_points.hpp"
#include "core/robot/robot_file.hpp"
#include "core/sag/sagging_cable.hpp"

using namespace cdpr;

namespace {

// Poses of CDPR4's workspace and an unstretched length `strain` shorter than the straight L_TE.
struct SagPose {
  int cable;
  core::Vec3 P;
  double unstretched;
  core::CableGeometry<double> straight;
};

std::vector<SagPose> sag_poses(const core::Robot& robot, int count, double strain) {
  std::vector<SagPose> out;
  for (int k = 0; k < count; ++k) {
    const auto u = [&](std::uint64_t d) { return core::keyed_uniform(33, static_cast<std::uint64_t>(k), d); };
    const core::Vec3 P(3.0 * u(0) - 1.5, 3.0 * u(1) - 1.5, 0.5 + 3.5 * u(2));
    const int i = k % robot.cable_count();
    const auto g = core::cable_geometry<double>(robot.pulleys[i], robot.winches[i], robot.pulley_of(i), P);
    REQUIRE(g.valid());
    out.push_back({i, P, g.L_TE / (1.0 + strain), g});
  }
  return out;
}

// Poses within h + r_p of cable 1's swivel axis in top view, where the cable leaves the
// sheave's inner side (its tangent point farther from the axis than the platform).
std::vector<SagPose> inner_side_poses(const core::Robot& robot, int count, double strain) {
  std::vector<SagPose> out;
  const core::Vec3& A = robot.pulleys[0];
  for (int k = 0; out.size() < static_cast<std::size_t>(count) && k < 10 * count; ++k) {
    const auto u = [&](std::uint64_t d) { return core::keyed_uniform(34, static_cast<std::uint64_t>(k), d); };
    const double rho = 0.02 + 0.14 * u(0), phi = 0.5 * M_PI * u(1);
    const core::Vec3 P = A + core::Vec3(rho * std::cos(phi), rho * std::sin(phi), -0.5 - 3.5 * u(2));
    const auto g = core::cable_geometry<double>(robot.pulleys[0], robot.winches[0], robot.pulley_of(0), P);
    if (!g.valid() || !((g.D - A).head<2>().norm() > rho)) continue;
    out.push_back({0, P, g.L_TE / (1.0 + strain), g});
  }
  return out;
}

}  // namespace

core::Robot cdpr4_with(core::Joint joint) {
  core::Robot robot = core::preset_robot("cdpr4");
  robot.pulley.joint = joint;  // none: fixed exit points, the standard model's geometry
  return robot;
}

TEST_CASE("Sagging cable: without weight it is the straight elastic cable", "[catenary]") {
  for (const core::Robot& robot : {cdpr4_with(core::Joint::kSR), cdpr4_with(core::Joint::kDR), cdpr4_with(core::Joint::kNone)})
  for (const SagPose& s : sag_poses(robot, 100, 2e-4)) {
    const core::SaggingCable c = core::sagging_cable(robot, s.cable, s.P, s.unstretched, 0.0);
    REQUIRE(c.status == core::CatenaryStatus::kConverged);
    const double t = robot.axial_stiffness(s.cable) * (s.straight.L_TE / s.unstretched - 1.0);
    CHECK((c.D - s.straight.D).norm() < 1e-9);
    CHECK((c.force_on_platform + t * s.straight.u_E).norm() < 1e-9 * t);
  }
}

TEST_CASE("Sagging cable: leaving the sheave's inner side, it is mirrored", "[catenary]") {
  for (const core::Robot& robot : {cdpr4_with(core::Joint::kSR), cdpr4_with(core::Joint::kDR)}) {
    const std::vector<SagPose> poses = inner_side_poses(robot, 30, 2e-4);
    REQUIRE(poses.size() == 30);
    for (const SagPose& s : poses) {
      const core::SaggingCable straight = core::sagging_cable(robot, s.cable, s.P, s.unstretched, 0.0);
      REQUIRE(straight.status == core::CatenaryStatus::kConverged);
      const double t = robot.axial_stiffness(s.cable) * (s.straight.L_TE / s.unstretched - 1.0);
      CHECK((straight.D - s.straight.D).norm() < 1e-9);
      CHECK((straight.force_on_platform + t * s.straight.u_E).norm() < 1e-9 * t);
      // With weight the catenary, mirrored towards the axis, ends at P.
      const double w = 0.0625 * 9.81;
      const core::SaggingCable c = core::sagging_cable(robot, s.cable, s.P, s.unstretched, w);
      REQUIRE(c.status == core::CatenaryStatus::kConverged);
      const core::CatenaryCable cable{c.useful_unstretched, robot.axial_stiffness(s.cable), w};
      const core::Vec3 towards_P = (s.P - c.D).cwiseProduct(core::Vec3(1, 1, 0)).normalized();
      const Eigen::Vector2d end = core::catenary_point(cable, c.forces, c.useful_unstretched);
      CHECK((c.D + end.x() * towards_P + core::Vec3(0, 0, end.y()) - s.P).norm() < 1e-9);
      CHECK(c.force_on_platform.head<2>().dot(towards_P.head<2>()) < 0.0);  // it pulls P towards D
    }
  }
}

TEST_CASE("Sagging cable: the catenary ends at P and leaves along the sheave", "[catenary]") {
  const double w = 0.0625 * 9.81;  // 4 mm steel cable
  for (const core::Robot& robot : {cdpr4_with(core::Joint::kSR), cdpr4_with(core::Joint::kDR)})
  for (const SagPose& s : sag_poses(robot, 100, 2e-4)) {
    const core::SaggingCable c = core::sagging_cable(robot, s.cable, s.P, s.unstretched, w);
    REQUIRE(c.status == core::CatenaryStatus::kConverged);
    // The catenary from D under the solved forces, in the pulley plane, ends at P.
    const core::CatenaryCable cable{c.useful_unstretched, robot.axial_stiffness(s.cable), w};
    const core::Vec3 u = (s.P - c.D).cwiseProduct(core::Vec3(1, 1, 0)).normalized();
    const Eigen::Vector2d end = core::catenary_point(cable, c.forces, c.useful_unstretched);
    CHECK((c.D + end.x() * u + core::Vec3(0, 0, end.y()) - s.P).norm() < 1e-9);
    // Its direction at D (a short second-order difference) is the sheave's travel direction.
    const double h = 1e-4;
    const Eigen::Vector2d d = (-3.0 * core::catenary_point(cable, c.forces, 0.0) + 4.0 * core::catenary_point(cable, c.forces, h) -
                               core::catenary_point(cable, c.forces, 2 * h)) / (2 * h);
    const Eigen::Vector2d travel(std::sin(c.theta_D), -std::cos(c.theta_D));
    CHECK(std::abs(std::atan2(d.x() * travel.y() - d.y() * travel.x(), d.dot(travel))) < 1e-9);
    CHECK(c.tension_at_sheave > 0.0);
    CHECK(c.useful_unstretched < s.unstretched);
    // D is on the sheave, whose centre is the straight model's (DR: the paper's bisector at P).
    CHECK(std::abs((c.D - s.straight.H).norm() - robot.pulley.radius) < 1e-12);
  }
}

TEST_CASE("Sagging cable: from a fixed exit point, the vertical balance, and bad weights refused", "[catenary]") {
  core::Robot robot = core::preset_robot("cdpr4");
  robot.pulley.joint = core::Joint::kNone;
  const double w = 0.0625 * 9.81;
  for (const SagPose& s : sag_poses(robot, 40, 2e-4)) {
    const core::SaggingCable c = core::sagging_cable(robot, s.cable, s.P, s.unstretched, w);
    REQUIRE(c.status == core::CatenaryStatus::kConverged);
    CHECK((c.D - robot.pulleys[static_cast<std::size_t>(s.cable)]).norm() < 1e-12);
    // The rest of the unstretched length hangs vertically from A to the winch, pulled by the
    // catenary's tension at A at the top and stretched by it less its own weight below.
    const double EA = robot.axial_stiffness(s.cable), dead0 = s.unstretched - c.useful_unstretched;
    const double l_d = (robot.pulleys[static_cast<std::size_t>(s.cable)] - robot.winches[static_cast<std::size_t>(s.cable)]).norm();
    CHECK(std::abs(dead0 * (1.0 + c.tension_at_sheave / EA) - w * dead0 * dead0 / (2.0 * EA) - l_d) < 1e-9);
  }
  CHECK_THROWS_WITH(core::sagging_cable(robot, 0, core::Vec3(0, 0, 2), 9.0, -1.0), Catch::Matchers::Contains("w = -1 N/m"));
}

TEST_CASE("Sagging cable: the force's and the unknowns' Jacobians are their central differences", "[catenary]") {
  const double w = 0.0625 * 9.81;
  for (const core::Robot& robot : {cdpr4_with(core::Joint::kSR), cdpr4_with(core::Joint::kDR), cdpr4_with(core::Joint::kNone)})
  for (const SagPose& s : sag_poses(robot, 20, 2e-4)) {
    const core::SaggingCable c = core::sagging_cable(robot, s.cable, s.P, s.unstretched, w);
    REQUIRE(c.status == core::CatenaryStatus::kConverged);
    const double step = 1e-6;
    for (int k = 0; k < 3; ++k) {
      const core::Vec3 e = step * core::Vec3::Unit(k);
      const core::SaggingCable plus = core::sagging_cable(robot, s.cable, s.P + e, s.unstretched, w);
      const core::SaggingCable minus = core::sagging_cable(robot, s.cable, s.P - e, s.unstretched, w);
      const core::Vec3 numeric = (plus.force_on_platform - minus.force_on_platform) / (2.0 * step);
      CHECK((c.force_jacobian.col(k) - numeric).norm() <= 1e-6 * c.force_jacobian.norm());
      // The unknowns' (a warm start's prediction), row by row: theta_D, H, V_e, L_u. Within
      // 1e-4: the factorisation behind it can be a Newton step behind (docs/sag.md's limits),
      // off by about 1e-5 here.
      const Eigen::Vector4d by_P = (plus.unknowns - minus.unknowns) / (2.0 * step);
      for (int row = 0; row < 4; ++row) {
        CHECK(std::abs(c.unknowns_by_P(row, k) - by_P[row]) <= 1e-4 * c.unknowns_by_P.row(row).norm() + 1e-12);
      }
    }
  }
}

TEST_CASE("Sagging cable, exact DR: the lever arm bisects the cable's own directions at the sheave", "[catenary]") {
  const core::Robot robot = cdpr4_with(core::Joint::kDR);
  std::vector<SagPose> poses = sag_poses(robot, 30, 2e-4);
  for (const SagPose& s : inner_side_poses(robot, 10, 2e-4)) poses.push_back(s);  // the mirrored side too
  // With weight, and weightless (a fixed point started on itself: its derivatives still converge).
  int solved = 0, apart = 0;
  for (const double w : {0.0625 * 9.81, 0.0})
  for (const SagPose& s : poses) {
    ++solved;
    const core::SaggingCable c = core::sagging_cable(robot, s.cable, s.P, s.unstretched, w, nullptr, true);
    REQUIRE(c.status == core::CatenaryStatus::kConverged);
    const core::Vec3 arm = c.sheave_centre - robot.pulleys[s.cable];
    // The pulls on the sheave, towards the winch at K and along the catenary at D, have equal
    // magnitudes (a frictionless sheave): their resultant, along their bisector, passes through
    // A, pointing from A to the centre.
    const core::Vec3 bisector = ((robot.winches[s.cable] - c.K).normalized() + c.force_on_sheave.normalized()).normalized();
    CHECK(arm.normalized().cross(bisector).norm() < 1e-12);
    CHECK(arm.dot(bisector) > 0.0);
    // The paper's bisector of the rays A -> C and A -> P is another centre (up to millimetres away).
    const core::SaggingCable paper = core::sagging_cable(robot, s.cable, s.P, s.unstretched, w);
    apart += (paper.sheave_centre - c.sheave_centre).norm() > 1e-6;
    // Its force Jacobian (P enters only at the catenary's end) against central differences.
    const double step = 1e-6;
    for (int k = 0; k < 3; ++k) {
      const core::Vec3 e = step * core::Vec3::Unit(k);
      const core::SaggingCable plus = core::sagging_cable(robot, s.cable, s.P + e, s.unstretched, w, nullptr, true);
      const core::SaggingCable minus = core::sagging_cable(robot, s.cable, s.P - e, s.unstretched, w, nullptr, true);
      const core::Vec3 numeric = (plus.force_on_platform - minus.force_on_platform) / (2.0 * step);
      CHECK((c.force_jacobian.col(k) - numeric).norm() <= 1e-6 * c.force_jacobian.norm());
    }
  }
  CHECK(apart >= 0.8 * solved);
}

TEST_CASE("Sagging cable: a warm start converges to the cold start's cable", "[catenary]") {
  const core::Robot robot = core::preset_robot("cdpr4");
  const double w = 0.0625 * 9.81;
  for (const SagPose& s : sag_poses(robot, 20, 2e-4)) {
    const core::SaggingCable near = core::sagging_cable(robot, s.cable, s.P + core::Vec3(0.01, -0.01, 0.02), s.unstretched, w);
    const core::SaggingCable cold = core::sagging_cable(robot, s.cable, s.P, s.unstretched, w);
    const core::SaggingCable warm = core::sagging_cable(robot, s.cable, s.P, s.unstretched, w, &near);
    REQUIRE(warm.status == core::CatenaryStatus::kConverged);
    CHECK((warm.force_on_platform - cold.force_on_platform).norm() < 1e-9 * cold.force_on_platform.norm());
    CHECK((warm.D - cold.D).norm() < 1e-12);
    // The start is a nearby solve's first-order prediction: 0.024 mm away (2 % of the
    // cable's stretch) its error is second order, far below the first-order change.
    const core::SaggingCable close = core::sagging_cable(robot, s.cable, s.P + core::Vec3(1e-5, -1e-5, 2e-5), s.unstretched, w);
    const Eigen::Vector4d predicted = close.unknowns + close.unknowns_by_P * (s.P - close.P);
    for (int row = 0; row < 4; ++row) {
      const double change = std::abs(close.unknowns[row] - cold.unknowns[row]);
      CHECK(std::abs(predicted[row] - cold.unknowns[row]) <= 0.1 * change + 1e-12 * (1.0 + std::abs(cold.unknowns[row])));
    }
  }
}

TEST_CASE("Sagging cable: the sag is the largest distance from the chord", "[catenary]") {
  const core::Robot robot = core::preset_robot("cdpr4");
  const double w = 0.0625 * 9.81;
  for (const SagPose& s : sag_poses(robot, 10, 2e-4)) {
    const core::SaggingCable c = core::sagging_cable(robot, s.cable, s.P, s.unstretched, w);
    REQUIRE(c.status == core::CatenaryStatus::kConverged);
    // Sampled in 3-D: the curve in the pulley plane lifted, its distance to the line D P.
    const core::Vec3 chord = (s.P - c.D).normalized();
    const core::Vec3 u = core::Vec3(s.P.x() - robot.pulleys[s.cable].x(), s.P.y() - robot.pulleys[s.cable].y(), 0.0).normalized();
    const core::CatenaryCable cable{c.useful_unstretched, robot.axial_stiffness(s.cable), w};
    double sampled = 0.0;
    for (const Eigen::Vector2d& q : core::catenary_curve(cable, c.forces, 2001)) {
      const core::Vec3 X = c.D + q.x() * u + core::Vec3(0.0, 0.0, q.y());
      sampled = std::max(sampled, (X - c.D).cross(chord).norm());
    }
    const double sag = core::catenary_sag(c, s.P, robot.axial_stiffness(s.cable), w);
    CHECK(sag > 0.0);
    CHECK(sag >= sampled - 1e-12);
    CHECK(sag <= sampled + 1e-6 * sag);  // the samples are 1/2000 of the cable apart
  }
}
