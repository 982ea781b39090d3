// Cross-check against an independent implementation of MODEL.md (reference_model.hpp: full
// 3-D construction, finite-difference Newton), at random poses, robots and parameters.
#include <catch2/catch.hpp>

#include "core/three_cable/point_evaluation.hpp"
#include "tests/core/reference_model.hpp"
#include "tests/core/test_robots.hpp"
#include "tests/tolerances.hpp"

using namespace cdpr;
using core::Vec3;

namespace {

reference::RefRobot to_reference(const core::Robot& robot) {
  reference::RefRobot ref;
  ref.A = robot.pulleys;
  ref.C = robot.winches;
  ref.mass = robot.platform_mass;
  ref.g = robot.gravity;
  ref.E = robot.cable.young_modulus;
  ref.diameter = robot.cable.diameter;
  ref.max_tension = robot.cable.max_tension;
  ref.joint = static_cast<int>(robot.pulley.joint);
  ref.h = robot.pulley.lever_arm;
  ref.r_p = robot.pulley.radius;
  return ref;
}

void compare(const core::Robot& robot, const std::vector<Vec3>& points) {
  const reference::RefRobot ref = to_reference(robot);
  for (const Vec3& p : points) {
    const core::PointResult ours = core::evaluate_point(robot, p, {});
    const reference::RefPointResult theirs = reference::ref_solve(ref, p);
    INFO("p_des " << p.transpose());
    for (int i = 0; i < robot.cable_count(); ++i) {
      const auto g =
          core::cable_geometry<double>(robot.pulleys[i], robot.winches[i], robot.pulley, p);
      if (g.valid()) CHECK(std::abs(g.L_TE - reference::ref_L_TE(ref, i, p)) < 1e-9);
    }
    REQUIRE(ours.candidates.size() == theirs.candidates.size());
    for (std::size_t s = 0; s < ours.candidates.size(); ++s) {
      const core::SetResult& a = ours.candidates[s];
      const reference::RefSetResult& b = theirs.candidates[s];
      REQUIRE(a.set == b.set);
      CHECK(a.feasible() == b.feasible);
      if (a.feasible() && b.feasible) {
        CHECK((a.p - b.p).norm() < test::kIndependentAgreement);
        CHECK((a.tensions - b.tensions).cwiseAbs().maxCoeff() < 1e-3);
      }
    }
    CHECK(ours.feasible() == (theirs.best >= 0));
    if (ours.feasible() && theirs.best >= 0) CHECK(ours.best == theirs.best);
  }
}

}  // namespace

TEST_CASE("Independent implementation agrees on the presets", "[core][reference]") {
  for (const char* preset : {"cdpr3", "cdpr4"}) {
    for (core::Joint joint : {core::Joint::kNone, core::Joint::kSR, core::Joint::kDR}) {
      INFO(preset << " " << core::to_string(joint));
      const core::Robot robot = test::make_robot(preset, joint, 0.12, 0.05);
      compare(robot, core::random_frame_points(robot, 60, 31));
    }
  }
}

TEST_CASE("Independent implementation agrees on random robots and parameters",
          "[core][reference]") {
  for (std::uint64_t seed = 1; seed <= 12; ++seed) {
    const core::Robot robot = test::random_robot(seed);
    INFO("robot seed " << seed << ", " << robot.cable_count() << " cables, joint "
                       << core::to_string(robot.pulley.joint));
    compare(robot, core::random_frame_points(robot, 25, 100 + seed, 0.2));
  }
}
