// `cdpr study sag` (studies/sag/sag_study.hpp): its displacements are the two models' poses
// apart, its counts are those of the displacements, sag grows with the robot's size, and bad
// settings are refused.
#include <catch2/catch.hpp>

#include <cmath>
#include <filesystem>

#include "core/every_cable/every_cable_equilibrium.hpp"
#include "core/rigid/rigid_equilibrium.hpp"
#include "studies/sag/sag_study.hpp"
#include "tests/studies/study_test_context.hpp"
#include "tests/temp_dir.hpp"

using namespace cdpr;

TEST_CASE("Sag study: the displacements are the straight and catenary poses apart", "[sag]") {
  const test::TempDir dir;
  studies::StudyContext ctx = test::study_context("cdpr4", core::Joint::kSR, dir.path());
  ctx.options.model.cables = core::CableModel::kAll;
  const studies::SagResult r = studies::run_sag(ctx, {7, {1e-3, 5e-3}});
  REQUIRE(r.cases.size() == 6);
  for (const studies::SagCase& c : r.cases) {
    INFO(c.label);
    REQUIRE(c.both_feasible > 0);
    CHECK(c.robot.cable.linear_mass == studies::steel_rope_linear_mass(c.robot.cable.diameter));
    std::size_t beyond_1mm = 0;
    for (std::size_t n = 0; n < c.displacement.size(); ++n) {
      if (std::isnan(c.displacement[n])) continue;
      beyond_1mm += c.displacement[n] > 1e-3;
      CHECK(c.displacement[n] == (c.catenary[n].p - c.straight[n].p).norm());
    }
    CHECK(beyond_1mm == c.beyond[0]);
    CHECK(c.beyond[1] <= c.beyond[0]);
    CHECK(c.median_displacement <= c.max_displacement);
  }
  // One node solved afresh: the study's catenary pose is the all-cable catenary equilibrium.
  const studies::SagCase& c = r.cases[0];
  std::size_t node = 0;
  while (std::isnan(c.displacement[node])) ++node;
  core::EvaluationOptions catenary = ctx.options;
  catenary.model.cable_shape = core::CableShape::kCatenary;
  CHECK((core::solve_every_cable(c.robot, c.catenary[node].p_des, catenary).p - c.catenary[node].p).norm() < 1e-12);
  // Sag grows with the span (the weight of a cable over it, and its sag, go with its square).
  CHECK(r.cases[4].median_displacement > r.cases[2].median_displacement);
  CHECK(r.cases[5].median_displacement > r.cases[4].median_displacement);
  CHECK(std::filesystem::is_empty(dir.path()) == false);
}

TEST_CASE("Sag study: the steel rope's linear mass and bad settings", "[sag]") {
  // 0.634 x 7850 kg/m^3 x pi d^2 / 4: 0.0625 kg/m at 4 mm, 0.141 at 6 mm.
  CHECK(studies::steel_rope_linear_mass(0.004) == Approx(0.0625).epsilon(1e-3));
  CHECK(studies::steel_rope_linear_mass(0.006) == Approx(0.1407).epsilon(1e-3));
  CHECK_THROWS_WITH(studies::validate(studies::SagSettings{1, {1e-3}}), Catch::Contains("--n = 1"));
  CHECK_THROWS_WITH(studies::validate(studies::SagSettings{5, {0.0}}), Catch::Contains("limit"));
}
