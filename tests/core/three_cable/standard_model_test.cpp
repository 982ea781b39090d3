// h = r_p = 0 recovers the standard model (MODEL.md §3 "none").
#include <catch2/catch.hpp>

#include <Eigen/LU>

#include "core/cable/cable_geometry.hpp"
#include "core/three_cable/point_evaluation.hpp"
#include "core/math/trilateration.hpp"
#include "tests/core/test_robots.hpp"
#include "tests/tolerances.hpp"

using namespace cdpr;
using core::Vec3;

TEST_CASE("h = r_p = 0: L_TE equals L_TS for every joint", "[core][standard]") {
  for (core::Joint joint : {core::Joint::kNone, core::Joint::kSR, core::Joint::kDR}) {
    core::Robot robot = core::preset_robot("cdpr4");
    robot.pulley = {joint, 0.0, 0.0};  // the geometry itself, below the validation layer
    for (const Vec3& p : core::random_frame_points(robot, 200, 3)) {
      for (int i = 0; i < 4; ++i) {
        const auto g =
            core::cable_geometry<double>(robot.pulleys[i], robot.winches[i], robot.pulley, p);
        REQUIRE(g.valid());
        CHECK(std::abs(g.L_TE - core::standard_length<double>(robot.pulleys[i], robot.winches[i],
                                                              p)) < test::kRoundOff);
        CHECK((g.D - robot.pulleys[i]).norm() < test::kRoundOff);
      }
    }
  }
}

TEST_CASE("h = r_p = 0 with rigid cables: zero pose error", "[core][standard]") {
  const core::Robot robot = test::make_robot("cdpr3", core::Joint::kNone);
  core::EvaluationOptions options;
  options.model.elastic = false;
  for (core::SolverKind kind : {core::SolverKind::kNewton, core::SolverKind::kPaper}) {
    options.solver.kind = kind;
    for (const Vec3& p : core::random_frame_points(robot, 100, 5)) {
      const core::PointResult point = core::evaluate_point(robot, p, options);
      // Solved (feasible or over tension near the top): the commanded pose exactly.
      const core::SetResult& c = point.candidates.front();
      REQUIRE((c.feasible() || c.status == core::SetStatus::kOverTension));
      CHECK(c.error < 1e-10);
    }
  }
}

// The standard elastic model written out independently: spheres about the fixed A_i with
// radii L0 (1 + t/ES) - |A_i C_i|, tensions from the directions A_i -> P, iterated.
Vec3 standard_elastic_pose(const core::Robot& robot, const core::CableSet& set,
                           const Vec3& p_des) {
  const double compliance = 1.0 / robot.cable.axial_stiffness();
  std::array<Vec3, 3> centres;
  Vec3 dead, unstretched, tensions = Vec3::Zero();
  for (int k = 0; k < 3; ++k) {
    centres[k] = robot.pulleys[set[k]];
    dead[k] = (robot.pulleys[set[k]] - robot.winches[set[k]]).norm();
    unstretched[k] = (p_des - centres[k]).norm() + dead[k];
  }
  Vec3 p = p_des;
  for (int it = 0; it < 200; ++it) {
    const Vec3 radii = unstretched.cwiseProduct(Vec3::Ones() + compliance * tensions) - dead;
    p = *core::lower_sphere_intersection(centres, radii);
    Eigen::Matrix3d U;
    for (int k = 0; k < 3; ++k) U.col(k) = (p - centres[k]).normalized();
    tensions = U.inverse() * robot.external_force();
  }
  return p;
}

TEST_CASE("h = r_p = 0 with elastic cables: the standard elastic model's pose",
          "[core][standard]") {
  for (const char* preset : {"cdpr3", "cdpr4"}) {
    const core::Robot robot = test::make_robot(preset, core::Joint::kNone);
    for (const Vec3& p : core::random_frame_points(robot, 100, 9)) {
      const core::PointResult point = core::evaluate_point(robot, p, {});
      for (const core::SetResult& c : point.candidates) {
        if (!c.feasible()) continue;
        CHECK((c.p - standard_elastic_pose(robot, c.set, p)).norm() < 1e-9);
        CHECK(c.error > 0.0);  // elastic cables stretch: the platform sags
      }
    }
  }
}
