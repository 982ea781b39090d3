// Pulleys on tilted axes in the equilibria (MODEL.md §11): the solvers with the analytic
// Jacobians and with Jets reach the same pose, the pose is an equilibrium of the force
// balance, and joint none does not see the axes at all.
#include <catch2/catch.hpp>

#include "core/equilibrium/equilibrium_model.hpp"
#include "core/every_cable/every_cable_equilibrium.hpp"
#include "core/every_cable/every_cable_problem.hpp"
#include "core/rigid/rigid_equilibrium.hpp"
#include "core/robot/caspr_import.hpp"
#include "tests/core/test_robots.hpp"

using namespace cdpr;
using core::Vec3;

namespace {

// CDPR4 with every pulley's axis tilted 25 degrees towards the frame's centre, its winch 4 m
// behind it on that axis.
core::Robot tilted_cdpr4(core::Joint joint) {
  core::Robot robot = test::make_robot("cdpr4", joint);
  robot.floor = 0.0;
  for (int i = 0; i < robot.cable_count(); ++i) {
    const Vec3 inward = -Vec3(robot.pulleys[i].x(), robot.pulleys[i].y(), 0.0).normalized();
    const Vec3 axis = (std::cos(25 * M_PI / 180) * Vec3::UnitZ() - std::sin(25 * M_PI / 180) * inward).normalized();
    robot.pulley_axes.push_back(axis);
    robot.winches[i] = robot.pulleys[i] - 4.0 * axis;
  }
  core::validate(robot);
  return robot;
}

core::EvaluationOptions every_cable() {
  core::EvaluationOptions o;
  o.model.cables = core::CableModel::kAll;
  return o;
}

}  // namespace

TEST_CASE("Tilted axes: analytic and Jet force balances reach one equilibrium", "[core][axis][every_cable]") {
  for (const core::Joint joint : {core::Joint::kSR, core::Joint::kDR}) {
    const core::Robot robot = tilted_cdpr4(joint);
    for (const Vec3& p : {Vec3(0.3, -0.4, 2.0), Vec3(-1.0, 0.5, 3.0), Vec3(1.2, 1.1, 1.0)}) {
      const core::EveryCableResult a = core::solve_every_cable(robot, p, every_cable(), core::EveryCableMethod::kForceBalance);
      const core::EveryCableResult j = core::solve_every_cable(robot, p, every_cable(), core::EveryCableMethod::kForceBalanceJets);
      CAPTURE(core::to_string(joint), p.transpose());
      REQUIRE(a.feasible());
      REQUIRE(j.feasible());
      CHECK((a.p - j.p).norm() < 1e-9);
      const core::EveryCableProblem problem = core::make_every_cable_problem(robot, p, false);
      Vec3 residual;
      REQUIRE(core::force_balance<double>(problem, a.p, &residual));
      CHECK(residual.norm() < 1e-6);
      CHECK(a.error > 1e-3);  // the tilted pulleys move the platform, as vertical ones do
    }
  }
}

TEST_CASE("Tilted axes: joint none does not see them", "[core][axis]") {
  const core::Robot tilted = tilted_cdpr4(core::Joint::kNone);
  core::Robot vertical = test::make_robot("cdpr4", core::Joint::kNone);
  vertical.floor = 0.0;
  for (int i = 0; i < 4; ++i) vertical.winches[i] = vertical.pulleys[i] - Vec3(0.0, 0.0, 4.0);
  const Vec3 p(0.3, -0.4, 2.0);
  const core::EveryCableResult a = core::solve_every_cable(tilted, p, every_cable());
  const core::EveryCableResult b = core::solve_every_cable(vertical, p, every_cable());
  REQUIRE(a.feasible());
  CHECK((a.p - b.p).norm() < 1e-12);  // the same dead lengths, the same fixed exit points
}

TEST_CASE("Tilted axes: a rigid platform's analytic and Jet Jacobians agree", "[core][axis][rigid]") {
  core::CasprImportOptions o;
  o.lower_axis = Vec3(0.0, 0.0, -1.0);  // the lower pulleys swivel about -z, their winches above them
  const std::string dir = std::string(CDPR_SOURCE_DIR) + "/examples/caspr/";
  const core::Robot robot = core::import_caspr_files(dir + "IPAnema_2_bodies.xml", dir + "IPAnema_2_cables.xml", o);
  core::EvaluationOptions options;
  options.model.controller = core::Controller::kPretensioned;
  options.model.min_tension = 20.0;
  const core::EquilibriumModel model(robot, options);
  const Vec3 p(0.5, -0.3, 3.0);
  const std::optional<std::vector<double>> lengths = model.controller_lengths(p, core::Mat3::Identity());
  REQUIRE(lengths);
  const core::CommandedLengths commanded{*lengths, Vec3::Zero()};
  const core::RigidResult a = core::solve_rigid_platform(robot, p, core::Mat3::Identity(), options,
                                                         core::RigidJacobian::kAnalytic, &commanded);
  const core::RigidResult j = core::solve_rigid_platform(robot, p, core::Mat3::Identity(), options,
                                                         core::RigidJacobian::kJets, &commanded);
  CHECK(a.force_residual < 1e-6);
  CHECK((a.p - j.p).norm() < 1e-9);
  CHECK(a.error > 1e-3);
}
