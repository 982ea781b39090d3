// Each convention switch of feasibility and geometry changes a result the way it should:
// pushing sets flagged and refused by the strict bound, tension limits checked at the
// desired pose, the winches' exit height moving only the elastic part of the error.
#include <catch2/catch.hpp>

#include "core/three_cable/degm_problem.hpp"
#include "core/robot/frame.hpp"
#include "core/three_cable/point_evaluation.hpp"
#include "core/robot/random_points.hpp"
#include "tests/core/test_robots.hpp"

using namespace cdpr;
using core::Vec3;

TEST_CASE("Conventions: a pushing set is flagged, and refused by the positive lower bound", "[core][conventions]") {
  const core::Robot robot = test::make_robot("cdpr4", core::Joint::kSR, 0.1, 0.035);
  const Vec3 corner(-2.45, -2.5, 0.0);
  const core::PointResult loose = core::evaluate_point(robot, corner, {});
  REQUIRE(loose.feasible());
  CHECK(loose.chosen().pushing());
  CHECK(loose.chosen().tensions.minCoeff() <= 0.0);
  core::EvaluationOptions strict;
  strict.model.strict = true;
  const core::PointResult firm = core::evaluate_point(robot, corner, strict);
  for (const core::SetResult& c : firm.candidates) {
    CHECK((c.status == core::SetStatus::kSlack) == (c.pushing() && c.tensions.maxCoeff() <= robot.cable.max_tension));
  }
  if (firm.feasible()) CHECK_FALSE(firm.chosen().pushing());
}

TEST_CASE("Conventions: limits at the desired pose classify by the statics at p_des", "[core][conventions]") {
  const core::Robot robot = test::make_robot("cdpr4", core::Joint::kDR, 0.15, 0.035);
  core::EvaluationOptions desired;
  desired.model.tension_check = core::TensionCheck::kDesiredPose;
  std::size_t differ = 0;
  for (const Vec3& p : core::random_frame_points(robot, 300, 5, 0.05)) {
    for (const core::CableSet& set : core::candidate_sets(robot, p)) {
      const core::SetResult at_solved = core::evaluate_set(robot, set, p, p, {});
      const core::SetResult at_desired = core::evaluate_set(robot, set, p, p, desired);
      if (at_solved.status == core::SetStatus::kNotConverged || at_solved.status == core::SetStatus::kInaccessible) continue;
      // The same solve; only the tensions the limit is checked on change.
      CHECK(at_desired.p == at_solved.p);
      const core::DegmState<double> statics =
          core::evaluate_degm<double>(core::make_degm_problem(robot, set, p, desired.model), p);
      if (!statics.valid) continue;
      const bool over = statics.tensions.maxCoeff() > robot.cable.max_tension;
      CHECK((at_desired.status == core::SetStatus::kOverTension) == over);
      differ += at_desired.status != at_solved.status;
    }
  }
  CHECK(differ > 0);  // near the top the sagging platform and p_des see different tensions
  CHECK(core::parse_tension_check("desired") == core::TensionCheck::kDesiredPose);
}

TEST_CASE("Conventions: raising the winches moves only the elastic part of the error", "[core][conventions]") {
  core::Robot floor = test::make_robot("cdpr4", core::Joint::kSR);
  core::Robot raised = floor;
  raised.floor = 0.0;
  for (Vec3& c : raised.winches) c.z() = 4.5;
  REQUIRE_NOTHROW(core::validate(raised));
  CHECK(core::Frame(raised).floor() == 0.0);  // the workspace keeps its floor
  core::EvaluationOptions rigid;
  rigid.model.elastic = false;
  const Vec3 p(0.4, -0.2, 1.5);
  const auto pose = [&](const core::Robot& r, const core::EvaluationOptions& o) {
    return core::evaluate_set(r, {1, 2, 3}, p, p, o).p;
  };
  // Rigid: the dead length nearly cancels (L_TS and L_TE lose the same vertical length); the
  // dead segment C-K is tilted by the pulley's offset, a few mm of it remain.
  const double rigid_change = (pose(floor, rigid) - pose(raised, rigid)).norm();
  CHECK(rigid_change < 5e-3);
  // Elastic: the stretch of each cable is proportional to its unstretched length, 4.5 m
  // shorter with the winches raised.
  const double sag_floor = pose(floor, rigid).z() - pose(floor, {}).z();
  const double sag_raised = pose(raised, rigid).z() - pose(raised, {}).z();
  double ratio = 0.0;
  for (int i : {1, 2, 3}) {
    ratio += core::standard_length<double>(raised.pulleys[i], raised.winches[i], p) /
             core::standard_length<double>(floor.pulleys[i], floor.winches[i], p) / 3.0;
  }
  CHECK(sag_raised / sag_floor == Approx(ratio).epsilon(0.1));
  CHECK(sag_raised < sag_floor);
  CHECK(sag_floor - sag_raised > 3 * rigid_change);
}

TEST_CASE("Per-cable Young's modulus: equal values are the shared one, different ones solve each cable's law", "[core][cables]") {
  core::Robot shared = test::make_robot("cdpr4", core::Joint::kDR);
  core::Robot each = shared;
  each.cable_young_modulus.assign(4, shared.cable.young_modulus);
  const Vec3 p(0.3, -0.4, 2.0);
  const core::SetResult a = core::evaluate_set(shared, {0, 1, 2}, p, p, {});
  const core::SetResult b = core::evaluate_set(each, {0, 1, 2}, p, p, {});
  CHECK(a.p == b.p);  // bit for bit
  each.cable_young_modulus = {60e9, 102.2e9, 150e9, 80e9};
  REQUIRE_NOTHROW(core::validate(each));
  const core::SetResult c = core::evaluate_set(each, {0, 1, 2}, p, p, {});
  REQUIRE(c.feasible());
  CHECK((c.p - a.p).norm() > 1e-4);
  // The solved pose satisfies every cable's own elastic law, eq. (13) with E_i.
  for (int k = 0; k < 3; ++k) {
    const auto g = core::cable_geometry<double>(each.pulleys[k], each.winches[k], each.pulley, c.p);
    const double L0 = core::standard_length<double>(each.pulleys[k], each.winches[k], p);
    CHECK(g.L_TE == Approx(L0 * (1 + c.tensions[k] / each.axial_stiffness(k))).margin(1e-9));
  }
  each.cable_young_modulus = {60e9, 102.2e9};
  CHECK_THROWS_WITH(core::validate(each), Catch::Matchers::Contains("has 2 values for 4 cables"));
  each.cable_young_modulus = {60e9, -1, 1e11, 1e11};
  CHECK_THROWS_WITH(core::validate(each), Catch::Matchers::Contains("cable.young_modulus[2] = -1 must be finite and > 0"));
}
