// DEGM_E solutions: the equations hold, the two solvers agree, the statuses are honest.
#include <catch2/catch.hpp>

#include <Eigen/LU>

#include "core/three_cable/point_evaluation.hpp"
#include "tests/core/test_robots.hpp"
#include "tests/tolerances.hpp"

using namespace cdpr;
using core::Vec3;

namespace {

// Independent check of the equations at the solved pose, from the per-cable geometry.
double equation_defect(const core::Robot& robot, const core::SetResult& r, const Vec3& p_des,
                       bool exact_dr) {
  double worst = 0.0;
  Eigen::Matrix3d U;
  std::array<double, 3> L_TE{};
  for (int k = 0; k < 3; ++k) {
    const int i = r.set[k];
    const auto g = core::cable_geometry<double>(robot.pulleys[i], robot.winches[i], robot.pulley,
                                                r.p, exact_dr);
    U.col(k) = g.u_E;
    L_TE[k] = g.L_TE;
  }
  const Vec3 t = U.fullPivLu().solve(robot.external_force());
  for (int k = 0; k < 3; ++k) {
    const int i = r.set[k];
    const double L0 = core::standard_length<double>(robot.pulleys[i], robot.winches[i], p_des);
    worst = std::max(worst, std::abs(L_TE[k] - L0 * (1 + t[k] / robot.cable.axial_stiffness())));
  }
  return worst;
}

}  // namespace

TEST_CASE("DEGM_E: solved poses satisfy the equations to 1e-9 m, solvers agree to 2e-5 m",
          "[core][solver]") {
  int compared = 0, paper_failures = 0;
  for (const char* preset : {"cdpr3", "cdpr4"}) {
    for (core::Joint joint : {core::Joint::kNone, core::Joint::kSR, core::Joint::kDR}) {
      for (bool exact : {false, true}) {
        if (exact && joint != core::Joint::kDR) continue;
        INFO(preset << " " << core::to_string(joint) << (exact ? " exact" : ""));
        const core::Robot robot = test::make_robot(preset, joint);
        core::EvaluationOptions newton, paper;
        newton.model.exact_dr = paper.model.exact_dr = exact;
        paper.solver.kind = core::SolverKind::kPaper;
        for (const Vec3& p : core::random_frame_points(robot, 250, 21)) {
          const core::PointResult a = core::evaluate_point(robot, p, newton);
          const core::PointResult b = core::evaluate_point(robot, p, paper);
          REQUIRE(a.candidates.size() == b.candidates.size());
          for (std::size_t s = 0; s < a.candidates.size(); ++s) {
            const core::SetResult& x = a.candidates[s];
            const core::SetResult& y = b.candidates[s];
            INFO("p_des " << p.transpose() << " set " << core::set_label(x.set));
            if (x.status == core::SetStatus::kInaccessible) continue;
            REQUIRE(x.status != core::SetStatus::kNotConverged);
            CHECK(x.residual <= test::kDegmResidual);
            CHECK(equation_defect(robot, x, p, exact) <= test::kDegmResidual);
            // Wherever both answers are feasible they must be the same pose. The paper's scheme
            // first solves the rigid DGM_E, which has no solution close under the pulleys
            // (the spheres of eq. 9 do not meet); it then fails with a status: rare.
            if (!x.feasible()) continue;
            if (!y.feasible()) {
              ++paper_failures;
              continue;
            }
            CHECK((x.p - y.p).norm() < test::kSolverAgreement);
            ++compared;
          }
        }
      }
    }
  }
  CHECK(compared > 2000);
  CHECK(paper_failures * 100 < compared);
}

TEST_CASE("DEGM_E: the chosen set is the feasible candidate of smallest error", "[core][solver]") {
  const core::Robot robot = test::make_robot("cdpr4", core::Joint::kSR);
  for (const Vec3& p : core::random_frame_points(robot, 200, 4)) {
    const core::PointResult point = core::evaluate_point(robot, p, {});
    REQUIRE(point.candidates.size() >= 2);  // off the diagonals there are exactly two
    for (const core::SetResult& c : point.candidates) {
      if (c.feasible()) {
        REQUIRE(point.feasible());
        CHECK(point.chosen().error <= c.error);
      }
    }
  }
}

TEST_CASE("DEGM_E: candidate sets on CDPR4 (MODEL.md §5)", "[core][sets]") {
  const core::Robot robot = core::preset_robot("cdpr4");
  using Sets = std::vector<core::CableSet>;
  CHECK(core::candidate_sets(robot, Vec3(0.5, -0.3, 1)) == Sets{{0, 1, 2}, {1, 2, 3}});
  CHECK(core::candidate_sets(robot, Vec3(-1.2, 0.7, 3)) == Sets{{0, 1, 3}, {0, 2, 3}});
  // On a diagonal every triangle that contains it: three of the four.
  CHECK(core::candidate_sets(robot, Vec3(1, 1, 2)).size() == 3);
  // At the centre, on both diagonals: all four.
  CHECK(core::candidate_sets(robot, Vec3(0, 0, 2)).size() == 4);
  CHECK(core::candidate_sets(core::preset_robot("cdpr3"), Vec3(0, 0, 2)) == Sets{{0, 1, 2}});
}

TEST_CASE("DEGM_E: statuses for over-tension, slack, and a pose under a pulley",
          "[core][status]") {
  core::Robot robot = test::make_robot("cdpr4", core::Joint::kSR);
  // High up near a wall the cables run almost horizontal: tensions explode past T_a.
  const core::PointResult high = core::evaluate_point(robot, Vec3(0.0, -2.3, 4.9), {});
  bool over = false;
  for (const auto& c : high.candidates) over |= c.status == core::SetStatus::kOverTension;
  CHECK(over);
  CHECK_FALSE(high.feasible());
  // A pose on the vertical of a pulley: that cable's plane is undefined.
  const core::PointResult under = core::evaluate_point(robot, Vec3(2.5, 2.5, 2.0), {});
  CHECK_FALSE(under.feasible());
  for (const auto& c : under.candidates) {
    const bool uses_A3 = c.set[0] == 2 || c.set[1] == 2 || c.set[2] == 2;
    if (uses_A3) CHECK(c.status == core::SetStatus::kInaccessible);
  }
  // On a diagonal the sets A123 and A134 hold p_des on an edge of their triangle; near the
  // corner A1 with SR pulleys the solved pose leaves the triangle and the off-diagonal cable
  // pushes (-10.9 N): slack in strict mode, feasible by default (MODEL.md §6).
  const Vec3 diagonal(-2.0, -2.0, 3.0);
  core::EvaluationOptions strict;
  strict.model.strict = true;
  const core::PointResult strict_point = core::evaluate_point(robot, diagonal, strict);
  const core::PointResult default_point = core::evaluate_point(robot, diagonal, {});
  REQUIRE(strict_point.candidates.size() == 3);
  CHECK(strict_point.candidates[0].status == core::SetStatus::kSlack);
  CHECK(strict_point.candidates[0].tensions.minCoeff() < 0.0);
  CHECK(default_point.candidates[0].status == core::SetStatus::kConverged);
  REQUIRE(strict_point.feasible());
  CHECK(strict_point.chosen().tensions.minCoeff() > 0.0);
  CHECK(strict_point.chosen().set == core::CableSet{0, 1, 3});
  CHECK(default_point.chosen().error < strict_point.chosen().error);
}
