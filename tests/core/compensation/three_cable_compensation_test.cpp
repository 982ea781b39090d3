// Compensated commands (core/compensation/three_cable_compensation.hpp): the extended model reaches p_des with them,
// solved from the standard command's pose; the analytic straight-cable case; the limit of
// no pulleys and rigid cables; bad input.
#include <catch2/catch.hpp>

#include <Eigen/LU>
#include <cmath>

#include "core/compensation/three_cable_compensation.hpp"
#include "core/three_cable/statics.hpp"
#include "tests/core/test_robots.hpp"

using namespace cdpr;
using Catch::Matchers::Contains;

TEST_CASE("Compensation: the extended model reaches p_des to 1e-9 m from the standard command's pose",
          "[core][compensation]") {
  for (const core::Joint joint : {core::Joint::kSR, core::Joint::kDR}) {
    for (const char* preset : {"cdpr4", "cdpr3"}) {
      const core::Robot robot = test::make_robot(preset, joint);
      // A residual tolerance below the 1e-9 m asserted, so that the assertion does not rest on
      // Newton overshooting the default (1e-9 m on the lengths).
      core::EvaluationOptions options;
      options.solver.residual_tolerance = 1e-11;
      int held = 0;
      for (const core::Vec3& p_des : test::half_metre_box()) {
        if (!core::inside_frame(robot, p_des)) continue;
        const core::PointResult standard = core::evaluate_point(robot, p_des, options);
        if (!standard.feasible()) continue;
        // Start where the standard command puts the platform: millimetres away.
        const core::Vec3 offset = standard.chosen().p - p_des;
        const core::CompensationResult r = core::compensate_point(robot, p_des, options, offset);
        for (std::size_t i = 0; i < r.commands.size(); ++i) {
          if (!r.commands[i].holds(robot.cable.max_tension)) continue;
          ++held;
          INFO(preset << " " << core::set_label(r.commands[i].set) << " at " << p_des.transpose());
          REQUIRE(r.reached[i].feasible());
          CHECK(r.reached[i].error <= 1e-9);
          // The solved tensions are the planned ones: the same equilibrium.
          CHECK((r.reached[i].tensions - r.commands[i].tensions).cwiseAbs().maxCoeff() <= 1e-4);
        }
        // Where the standard command is feasible, some set holds the platform: on the diagonals
        // and at the centre, with a cable at 0 N.
        INFO(preset << " " << core::to_string(joint) << " at " << p_des.transpose());
        CHECK(r.feasible());
      }
      INFO(preset << " " << core::to_string(joint));
      CHECK(held > 200);
    }
  }
}

TEST_CASE("Compensation: straight elastic cables give L0 = L_TS / (1 + t / (E S)) with the statics solved apart",
          "[core][compensation]") {
  const core::Robot robot = test::make_robot("cdpr4", core::Joint::kNone);
  const core::Vec3 p_des(0.4, -0.7, 1.8);
  const core::CableSet set{0, 1, 2};
  const core::CompensatedSet c = core::compensate_set(robot, set, p_des, core::ModelOptions{});
  REQUIRE(c.valid);
  // The statics of three straight cables: sum_i t_i (p - A_i) / |p - A_i| = (0, 0, -M g).
  Eigen::Matrix3d U;
  for (int k = 0; k < 3; ++k) U.col(k) = (p_des - robot.pulleys[set[k]]).normalized();
  const core::Vec3 t = U.partialPivLu().solve(core::Vec3(0, 0, -robot.platform_mass * robot.gravity));
  for (int k = 0; k < 3; ++k) {
    const double L_TS = (p_des - robot.pulleys[set[k]]).norm() + (robot.pulleys[set[k]] - robot.winches[set[k]]).norm();
    CHECK(c.tensions[k] == Approx(t[k]).epsilon(1e-12));
    CHECK(c.standard[k] == Approx(L_TS).epsilon(1e-14));
    CHECK(c.compensated[k] == Approx(L_TS / (1.0 + t[k] / robot.axial_stiffness(set[k]))).epsilon(1e-14));
    CHECK(c.compensated[k] < c.standard[k]);  // a taut cable is commanded shorter than its path
  }
}

TEST_CASE("Compensation: no pulleys and rigid cables command the standard lengths", "[core][compensation]") {
  const core::Robot robot = test::make_robot("cdpr4", core::Joint::kNone);
  core::ModelOptions rigid;
  rigid.elastic = false;
  for (const core::Vec3& p_des : test::half_metre_box()) {
    for (const core::CableSet& set : core::candidate_sets(robot, p_des)) {
      const core::CompensatedSet c = core::compensate_set(robot, set, p_des, rigid);
      REQUIRE(c.valid);
      CHECK((c.compensated - c.standard).cwiseAbs().maxCoeff() <= 1e-12);
    }
  }
}

TEST_CASE("Compensation: two solvers reach p_des with the compensated command", "[core][compensation]") {
  const core::Robot robot = test::make_robot("cdpr4", core::Joint::kDR);
  core::EvaluationOptions paper;
  paper.solver.kind = core::SolverKind::kPaper;
  paper.solver.epsilon_p = 1e-11;
  paper.solver.residual_tolerance = 1e-10;
  for (const core::Vec3& p_des : {core::Vec3(0.3, 0.2, 2.0), core::Vec3(-1.2, 0.9, 1.1), core::Vec3(1.4, -1.3, 3.2)}) {
    const core::CompensationResult newton = core::compensate_point(robot, p_des, core::EvaluationOptions{}, core::Vec3(2e-3, -1e-3, 3e-3));
    const core::CompensationResult nested = core::compensate_point(robot, p_des, paper, core::Vec3(2e-3, -1e-3, 3e-3));
    REQUIRE(newton.chosen >= 0);
    const auto i = static_cast<std::size_t>(newton.chosen);
    INFO(p_des.transpose());
    CHECK(newton.reached[i].error <= 1e-9);
    CHECK(nested.reached[i].feasible());
    CHECK(nested.reached[i].error <= 1e-8);
  }
}

TEST_CASE("Compensation: a pose outside the frame is refused with the value", "[core][compensation]") {
  const core::Robot robot = test::make_robot("cdpr4", core::Joint::kSR);
  CHECK_THROWS_WITH(core::compensate_point(robot, core::Vec3(0, 0, 7), core::EvaluationOptions{}), Contains("z = 7"));
  CHECK_THROWS_WITH(core::compensate_point(robot, core::Vec3(NAN, 0, 1), core::EvaluationOptions{}), Contains("nan"));
}
