// Compensated commands of redundant robots (core/compensation/every_cable_compensation.hpp): the planned
// tensions hold the platform within the bounds, the every-cable solvers started away from
// the desired pose reach it with the compensated lengths, and the independent reference
// (rigid_reference.hpp, its own geometry) finds the desired pose in equilibrium with them.
#include <catch2/catch.hpp>

#include <cmath>

#include "core/every_cable/every_cable_equilibrium.hpp"
#include "core/robot/random_points.hpp"
#include "core/compensation/every_cable_compensation.hpp"
#include "tests/core/reference_robot.hpp"
#include "tests/core/test_robots.hpp"

using namespace cdpr;
namespace rr = cdpr::test::rigid_reference;
using Catch::Matchers::Contains;

namespace {

// CoGiRo poses over most of its floor, tilted up to 8 degrees about each axis.
std::pair<core::Vec3, core::Mat3> cogiro_pose(std::uint64_t i) {
  auto u = [i](int which) { return core::keyed_uniform(23, i, static_cast<std::uint64_t>(which)); };
  const core::Vec3 p(-5.0 + 10.0 * u(0), -3.5 + 7.0 * u(1), 0.5 + 3.0 * u(2));
  const core::Vec3 rpy = (8.0 * M_PI / 180.0) * core::Vec3(2 * u(3) - 1, 2 * u(4) - 1, 2 * u(5) - 1);
  return {p, core::rotation_from_rpy(rpy)};
}

core::Robot cogiro(core::Joint joint) {
  core::Robot robot = core::preset_robot("cogiro");
  if (joint == core::Joint::kNone) robot.pulley = {core::Joint::kNone, 0.0, 0.0};
  if (joint == core::Joint::kDR) robot.pulley.joint = core::Joint::kDR;
  return robot;
}

// What every held command must satisfy, the solver's reached pose and the reference's check.
void check_command(const core::Robot& robot, const core::EveryCableCompensation& r, const core::Vec3& p_des,
                   const core::Mat3& R_des) {
  const core::EveryCableCommand& c = r.command;
  const core::Statics statics = core::every_cable_statics(robot, p_des, R_des, false);
  const Eigen::VectorXd t = c.distribution.tensions;
  CHECK((statics.structure * t - statics.wrench).norm() <= 1e-7);
  CHECK(t.minCoeff() >= c.lower - 1e-9);
  CHECK(t.maxCoeff() <= c.upper + 1e-9);
  REQUIRE(r.compensated.feasible());
  CHECK(r.compensated.error <= 1e-9);
  CHECK(r.compensated.orientation_error <= 1e-9);
  for (int i = 0; i < robot.cable_count(); ++i) CHECK(std::abs(r.compensated.tensions[i] - t[i]) <= 1e-4);
  if (robot.pulley.joint == core::Joint::kDR) return;  // the reference models SR and none only
  const rr::Robot reference = test::as_reference_robot(robot);
  CHECK(rr::wrench_residual(reference, c.compensated, {p_des, R_des}).norm() <= 1e-6);
}

}  // namespace

TEST_CASE("Redundant compensation: CDPR4 on every cable reaches p_des to 1e-9 m with tensions in bounds",
          "[core][compensation]") {
  for (const core::Joint joint : {core::Joint::kSR, core::Joint::kDR, core::Joint::kNone}) {
    const core::Robot robot = test::make_robot("cdpr4", joint);
    core::EvaluationOptions options;
    options.model.cables = core::CableModel::kAll;
    int held = 0;
    for (const core::Vec3& p_des : test::half_metre_box()) {
      if (!core::inside_frame(robot, p_des)) continue;
      // Start the compensated solve where the standard command puts the platform.
      const core::EveryCableResult standard = core::solve_every_cable(robot, p_des, options);
      if (!standard.feasible()) continue;
      const core::EveryCableCompensation r =
          core::compensate_every_cable_point(robot, p_des, core::Mat3::Identity(), options, standard.p - p_des);
      INFO(core::to_string(joint) << " at " << p_des.transpose() << ", "
                                  << core::to_string(r.command.distribution.method));
      REQUIRE(r.command.holds());
      check_command(robot, r, p_des, core::Mat3::Identity());
      ++held;
    }
    INFO(core::to_string(joint));
    CHECK(held > 200);
  }
}

TEST_CASE("Redundant compensation: CoGiRo reaches the tilted desired pose to 1e-9 m and 1e-9 rad",
          "[core][compensation]") {
  for (const core::Joint joint : {core::Joint::kSR, core::Joint::kDR, core::Joint::kNone}) {
    const core::Robot robot = cogiro(joint);
    core::EvaluationOptions options;
    options.model.min_tension = 100.0;
    int held = 0;
    for (std::uint64_t i = 0; i < 60; ++i) {
      const auto [p_des, R_des] = cogiro_pose(i);
      const core::EveryCableCompensation r =
          core::compensate_every_cable_point(robot, p_des, R_des, options, core::Vec3(0.004, -0.003, -0.005));
      if (!r.command.holds()) continue;
      INFO(core::to_string(joint) << " pose " << i << " at " << p_des.transpose());
      check_command(robot, r, p_des, R_des);
      for (double t : r.compensated.tensions) CHECK(t >= 100.0 - 1e-6);
      ++held;
    }
    INFO(core::to_string(joint));
    CHECK(held > 40);
  }
}

TEST_CASE("Redundant compensation: no pulleys and rigid-cable limits, and bad input refused", "[core][compensation]") {
  const core::Robot robot = cogiro(core::Joint::kNone);
  const core::Vec3 p_des(1.0, -0.5, 2.0);
  core::ModelOptions rigid;
  rigid.elastic = false;
  // Straight rigid cables are commanded their standard lengths.
  const core::EveryCableCommand c = core::compensate_every_cable(robot, p_des, core::Mat3::Identity(), rigid);
  REQUIRE(c.holds());
  for (int i = 0; i < robot.cable_count(); ++i) CHECK(std::abs(c.compensated[i] - c.standard[i]) <= 1e-12);
  core::EvaluationOptions options;
  options.model.elastic = false;
  CHECK_THROWS_WITH(core::compensate_every_cable_point(robot, p_des, core::Mat3::Identity(), options),
                    Contains("elastic"));
  CHECK_THROWS_WITH(core::compensate_every_cable_point(robot, core::Vec3(40.0, 0.0, 1.0), core::Mat3::Identity(), {}),
                    Contains("40"));
  const core::CommandedLengths short_list{{10.0, 10.0}, core::Vec3::Zero()};
  CHECK_THROWS_WITH(core::solve_rigid_platform(robot, p_des, core::Mat3::Identity(), {}, core::RigidJacobian::kAnalytic,
                                               &short_list),
                    Contains("2 commanded lengths for a robot of 8 cables"));
  core::CommandedLengths nan_length{std::vector<double>(8, 10.0), core::Vec3::Zero()};
  nan_length.lengths[3] = std::nan("");
  CHECK_THROWS_WITH(core::solve_rigid_platform(robot, p_des, core::Mat3::Identity(), {}, core::RigidJacobian::kAnalytic,
                                               &nan_length),
                    Contains("cable 4"));
}
