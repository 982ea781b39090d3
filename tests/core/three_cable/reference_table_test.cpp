// MODEL.md §7: every row of the reference table, from the preset robots and Table 1.
#include <catch2/catch.hpp>

#include "core/cable/cable_geometry.hpp"
#include "core/three_cable/point_evaluation.hpp"
#include "tests/core/test_robots.hpp"
#include "tests/tolerances.hpp"

using namespace cdpr;
using core::Vec3;

namespace {

struct ReferenceRow {
  const char* robot;
  core::Joint joint;
  double h, r_p;
  Vec3 p_des;
  std::vector<double> L_TS, L_TE;
  core::CableSet set;  // 0-based
  Vec3 p;
  double error_mm;
  Vec3 tensions;
};

const std::vector<ReferenceRow>& rows() {
  using core::Joint;
  static const std::vector<ReferenceRow> table = {
      {"cdpr4", Joint::kSR, 0.100, 0.0665, {0.5, -0.3, 1.0},
       {10.462600, 9.983974, 10.276362, 10.730620}, {10.555514, 10.093027, 10.374878, 10.816600},
       {1, 2, 3}, {0.519911, -0.290394, 1.109810}, 112.013, {2032.5, 175.5, 1639.8}},
      {"cdpr4", Joint::kDR, 0.100, 0.0665, {0.5, -0.3, 1.0},
       {10.462600, 9.983974, 10.276362, 10.730620}, {10.435739, 9.960762, 10.250721, 10.702319},
       {0, 1, 2}, {0.515800, -0.313648, 0.950511}, 53.713, {1576.9, 602.7, 1680.5}},
      {"cdpr3", Joint::kSR, 0.100, 0.0665, {0.3, 0.2, 2.5}, {9.097644, 8.713581, 8.682205},
       {9.168642, 8.795778, 8.765488}, {0, 1, 2}, {0.301655, 0.201240, 2.602451}, 102.472,
       {1179.3, 1593.8, 1621.3}},
      {"cdpr3", Joint::kDR, 0.100, 0.0665, {0.3, 0.2, 2.5}, {9.097644, 8.713581, 8.682205},
       {9.066402, 8.684383, 8.653216}, {0, 1, 2}, {0.302769, 0.201949, 2.440346}, 59.750,
       {1175.4, 1587.8, 1614.9}},
      {"cdpr4", Joint::kDR, 0.150, 0.035, {-1.2, 0.7, 3.0},
       {8.991240, 10.284884, 9.574932, 7.988311}, {8.805056, 10.104860, 9.391865, 7.795064},
       {0, 1, 3}, {-1.253906, 0.726725, 2.645735}, 359.338, {556.9, 1727.8, 2604.3}},
      {"cdpr4", Joint::kSR, 0.1077, 0.035, {1.0, 1.3, 0.5},
       {11.851277, 11.077829, 9.892852, 10.825805}, {11.851478, 11.091216, 9.948784, 10.845016},
       {0, 2, 3}, {1.018654, 1.332876, 0.527699}, 46.862, {999.5, 2252.8, 230.5}},
  };
  return table;
}

}  // namespace

TEST_CASE("MODEL.md §7 reference table is reproduced by both solvers", "[core][reference]") {
  for (core::SolverKind kind : {core::SolverKind::kNewton, core::SolverKind::kPaper}) {
    for (const ReferenceRow& row : rows()) {
      INFO(row.robot << " " << core::to_string(row.joint) << " h=" << row.h << " r_p=" << row.r_p
                     << " solver " << core::to_string(kind));
      const core::Robot robot = test::make_robot(row.robot, row.joint, row.h, row.r_p);
      core::validate(robot);
      for (int i = 0; i < robot.cable_count(); ++i) {
        const double standard =
            core::standard_length<double>(robot.pulleys[i], robot.winches[i], row.p_des);
        const auto extended = core::cable_geometry<double>(robot.pulleys[i], robot.winches[i],
                                                           robot.pulley, row.p_des);
        CHECK(standard == Approx(row.L_TS[i]).margin(test::kReferenceLength));
        REQUIRE(extended.valid());
        CHECK(extended.L_TE == Approx(row.L_TE[i]).margin(test::kReferenceLength));
      }
      core::EvaluationOptions options;
      options.solver.kind = kind;
      const core::PointResult point = core::evaluate_point(robot, row.p_des, options);
      REQUIRE(point.feasible());
      const core::SetResult& chosen = point.chosen();
      CHECK(chosen.set == row.set);
      // The paper's scheme stops at |dp| < eps_P = 1e-5 m, hence the looser pose check.
      const double pose_tolerance =
          kind == core::SolverKind::kNewton ? test::kReferencePose : test::kSolverAgreement;
      CHECK((chosen.p - row.p).cwiseAbs().maxCoeff() < pose_tolerance);
      CHECK(chosen.error * 1e3 == Approx(row.error_mm).margin(
                                      kind == core::SolverKind::kNewton ? 0.01 : 0.02));
      for (int k = 0; k < 3; ++k) {
        CHECK(chosen.tensions[k] == Approx(row.tensions[k]).margin(test::kReferenceTension));
      }
    }
  }
}
