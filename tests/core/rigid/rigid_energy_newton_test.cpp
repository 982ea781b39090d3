// Newton's method on the rigid platform's potential energy (core/rigid/rigid_energy_newton.hpp):
// every step it takes goes down V or halves the residual (its line search's contract), it
// reaches the minima the independent reference (rigid_reference.hpp) finds, in a few steps
// where Levenberg-Marquardt on |r|^2 creeps along a slack/taut switch, from a start with
// every cable slack, and the stable minimum beside a saddle where LM stopped.
#include <catch2/catch.hpp>

#include <vector>

#include "core/robot/random_points.hpp"
#include "core/rigid/rigid_energy_newton.hpp"
#include "core/rigid/rigid_equilibrium.hpp"
#include "tests/core/reference_robot.hpp"
#include "tests/core/rigid_reference.hpp"

namespace core = cdpr::core;
namespace rr = cdpr::test::rigid_reference;

namespace {

constexpr double kStopCost = 0.125 * core::kWrenchTolerance * core::kWrenchTolerance;

struct Run {
  core::EnergyNewtonResult result;
  std::vector<core::EnergyIterate> iterates;  ///< where each step started
};

// Newton from (start, R) with the analytic Jacobian, keeping every iterate it steps from.
Run newton(const core::RigidProblem& problem, const core::Vec3& start, const core::Mat3& R, int max_iterations = 50) {
  Run run;
  const core::WrenchJacobian jacobian = [&](const core::EnergyIterate& at) {
    run.iterates.push_back(at);
    return core::platform_wrench_jacobian(problem, at.p, at.R, at.cables);
  };
  run.result = core::newton_on_energy(problem, start, R, max_iterations, kStopCost, jacobian);
  // The last iterate, unless it stopped there without a step (it is then iterates' last).
  if (run.iterates.empty() || run.iterates.back().p != run.result.at.p || run.iterates.back().R != run.result.at.R) {
    run.iterates.push_back(run.result.at);
  }
  return run;
}

bool converged(const core::EnergyNewtonResult& r) { return r.at.valid && 0.5 * r.at.residual.squaredNorm() < kStopCost; }

core::Robot cogiro(core::Joint joint) {
  core::Robot robot = core::preset_robot("cogiro");
  robot.pulley.joint = joint;
  return robot;
}

}  // namespace

TEST_CASE("Newton on the energy: every step goes down V or halves the residual", "[rigid_newton]") {
  for (core::Joint joint : {core::Joint::kSR, core::Joint::kDR}) {
    const core::Robot robot = cogiro(joint);
    int solved = 0;
    for (const core::Vec3& p_des : core::random_frame_points(robot, 300, 2)) {
      const core::RigidProblem problem = core::make_rigid_problem(robot, p_des, core::Mat3::Identity(), false);
      const core::Vec3 start = p_des - core::Vec3(0.0, 0.0, 0.01);
      const Run run = newton(problem, start, core::Mat3::Identity());
      solved += converged(run.result);
      INFO(core::to_string(joint) << " pose " << p_des.transpose());
      for (std::size_t k = 1; k < run.iterates.size(); ++k) {
        const core::EnergyIterate& before = run.iterates[k - 1];
        const core::EnergyIterate& after = run.iterates[k];
        CHECK((after.energy < before.energy || after.residual.norm() <= 0.5 * before.residual.norm()));
      }
    }
    CHECK(solved >= 270);
  }
}

TEST_CASE("Newton on the energy: the reference's minima, in a few steps", "[rigid_newton]") {
  const core::Robot robot = cogiro(core::Joint::kSR);
  const rr::Robot reference = cdpr::test::as_reference_robot(robot);
  int compared = 0;
  for (const core::Vec3& p_des : core::random_frame_points(robot, 60, 3)) {
    const core::RigidProblem problem = core::make_rigid_problem(robot, p_des, core::Mat3::Identity(), false);
    const Run run = newton(problem, p_des - core::Vec3(0.0, 0.0, 0.01), core::Mat3::Identity());
    if (!converged(run.result)) continue;
    INFO("pose " << p_des.transpose());
    CHECK(run.result.iterations <= 25);
    const rr::Equilibrium e = rr::solve(reference, {p_des, core::Mat3::Identity()}, {run.result.at.p, run.result.at.R});
    REQUIRE(e.converged);
    CHECK(e.min_hessian_eigenvalue > 0.0);
    CHECK((e.pose.p - run.result.at.p).norm() < 1e-7);
    CHECK(rr::orientation_error(e.pose.R, run.result.at.R) < 1e-7);
    ++compared;
  }
  CHECK(compared >= 50);
}

// At this pose LM on |r|^2 from the desired pose took 43 iterations: its trust region crept
// at about 5 % a step with three cables slack, the equilibrium having two.
TEST_CASE("Newton on the energy: across a slack/taut switch in a few steps", "[rigid_newton]") {
  const core::Robot robot = cogiro(core::Joint::kSR);
  const core::Vec3 p_des(-1.8507, 5.1203, 1.4367);
  const core::RigidProblem problem = core::make_rigid_problem(robot, p_des, core::Mat3::Identity(), false);
  const Run run = newton(problem, p_des, core::Mat3::Identity());
  REQUIRE(converged(run.result));
  CHECK(run.result.iterations <= 12);
  int slack_on_the_way = 0;
  for (const core::EnergyIterate& at : run.iterates) {
    int slack = 0;
    for (std::size_t k = 0; k < at.cables.size(); ++k) slack += !(at.cables[k].L_TE > problem.L0[k]);
    slack_on_the_way = std::max(slack_on_the_way, slack);
  }
  CHECK(slack_on_the_way >= 3);
}

TEST_CASE("Newton on the energy: from a start with every cable slack", "[rigid_newton]") {
  const core::Robot robot = cogiro(core::Joint::kSR);
  const core::Vec3 p_des(0.5, -0.8, 1.5);
  const core::RigidProblem problem = core::make_rigid_problem(robot, p_des, core::Mat3::Identity(), false);
  const Run near = newton(problem, p_des, core::Mat3::Identity());
  REQUIRE(converged(near.result));
  const core::Vec3 high = p_des + core::Vec3(0.0, 0.0, 0.3);
  REQUIRE(core::taut_cables(problem, high, core::Mat3::Identity()) == 0);
  const Run far = newton(problem, high, core::Mat3::Identity(), 200);
  REQUIRE(converged(far.result));
  CHECK(far.result.iterations <= 20);
  CHECK((far.result.at.p - near.result.at.p).norm() < 1e-9);
  CHECK(core::orientation_error(far.result.at.R, near.result.at.R) < 1e-9);
  const rr::Equilibrium e = rr::solve(cdpr::test::as_reference_robot(robot), {p_des, core::Mat3::Identity()});
  REQUIRE(e.converged);
  CHECK((e.pose.p - far.result.at.p).norm() < 1e-7);
}

// At this pose (SR, h = 150 mm, r_p = 35 mm: one of the CoGiRo plan's tests), Levenberg-
// Marquardt on |r|^2 from the desired pose converged to a saddle of V 1 cm from the minimum
// (smallest stiffness eigenvalue -124 N/m: unstable), which cut the plan's RW_C in two.
TEST_CASE("Newton on the energy: the minimum beside a saddle that LM reached", "[rigid_newton]") {
  core::Robot robot = core::preset_robot("cogiro");
  robot.pulley = {core::Joint::kSR, 0.150, 0.035};
  const core::Vec3 p_des(-0.636364, 0.533333, 1.26);
  const core::RigidResult r = core::solve_rigid_platform(robot, p_des, core::Mat3::Identity(), {});
  REQUIRE(r.feasible());
  CHECK(r.min_stiffness_eigenvalue > 1e4);
  const rr::Equilibrium e = rr::solve(cdpr::test::as_reference_robot(robot), {p_des, core::Mat3::Identity()});
  REQUIRE(e.converged);
  CHECK(e.min_hessian_eigenvalue > 0.0);
  CHECK((e.pose.p - r.p).norm() < 1e-7);
  CHECK(rr::orientation_error(e.pose.R, r.R) < 1e-7);
}
