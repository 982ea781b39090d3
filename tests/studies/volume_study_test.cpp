// Volumes by cell counting: analytic cases, bad input.
#include <catch2/catch.hpp>

#include "studies/volume/volume_study.hpp"
#include "tests/studies/study_test_context.hpp"
#include "tests/temp_dir.hpp"

using namespace cdpr;
using Catch::Matchers::Contains;
using core::Vec3;

TEST_CASE("Volume by cell counting: a ball and a box of known volume", "[studies][volume]") {
  double cell = 0.0;
  const core::GridSpec grid = studies::cell_grid(Vec3(-1, -1, -1), Vec3(1, 1, 1), 0.02, &cell);
  CHECK(grid.n == std::array<int, 3>{100, 100, 100});
  studies::CellField ball, box;
  ball.grid = box.grid = grid;
  for (const Vec3& p : grid.nodes()) {
    studies::CellValue v;
    v.error = p.norm();  // "error" = distance to the centre: V_L(lim) is the ball of radius lim
    v.status = studies::PointStatus::kConverged;
    ball.values.push_back(v);
    v.error = p.cwiseAbs().maxCoeff();  // V_L(lim) is the cube of side 2 lim
    box.values.push_back(v);
  }
  CHECK(studies::limited_volume(ball, cell, 0.8) == Approx(4.0 / 3.0 * M_PI * 0.512).epsilon(0.005));
  CHECK(studies::limited_volume(box, cell, 0.5) == Approx(1.0).epsilon(1e-9));
  // Infeasible cells never count.
  for (auto& v : ball.values) v.status = studies::PointStatus::kOverTension;
  CHECK(studies::limited_volume(ball, cell, 10.0) == 0.0);
}

TEST_CASE("Volume study: bad input is rejected before any work", "[studies][volume]") {
  const test::TempDir dir;
  const studies::StudyContext ctx = test::study_context("cdpr4", core::Joint::kSR, dir.path().string());
  studies::VolumeSettings volume;
  volume.limits = {0.05, -0.1};
  CHECK_THROWS_WITH(studies::validate(ctx, volume), Contains("--limit = -0.1 m must be >= 0"));
  volume.limits = {};
  CHECK_THROWS_WITH(studies::validate(ctx, volume), Contains("at least one --limit"));
  volume.limits = {0.05};
  volume.spacing = 1e-4;
  CHECK_THROWS_WITH(studies::validate(ctx, volume), Contains("volume grid at 0.0001 m cells has") && Contains("budget"));
  CHECK_THROWS_WITH(studies::cell_grid(Vec3(0, 0, 0), Vec3(1, 1, 1), 0.0, nullptr), Contains("spacing = 0 m must be > 0"));
  CHECK_THROWS_WITH(studies::cell_grid(Vec3(0, 0, 0), Vec3(1, 0, 1), 0.1, nullptr), Contains("empty on axis y"));
}
