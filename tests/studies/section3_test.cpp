// The §3 studies: reached length, cell counting, RW_max, bad input.
#include <catch2/catch.hpp>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include "core/random_points.hpp"
#include "core/workspace.hpp"
#include "studies/section3/section3_study.hpp"
#include "studies/workspace_study.hpp"

using namespace cdpr;
using Catch::Matchers::Contains;
using core::Vec3;

namespace {

studies::StudyContext context(const std::string& preset, core::Joint joint, const std::string& out) {
  studies::StudyContext ctx;
  ctx.robot = core::preset_robot(preset);
  ctx.robot.pulley = {joint, 0.1, 0.0665};
  ctx.out_dir = out;
  return ctx;
}

}  // namespace

TEST_CASE("Path study: the reached length matches a bisection with evaluate_point",
          "[studies][path]") {
  for (core::Joint joint : {core::Joint::kSR, core::Joint::kDR}) {
    const studies::StudyContext ctx = context("cdpr4", joint, "test_out/path");
    const nlohmann::json summary = studies::run_path_study(ctx, {});
    const Vec3 from(-2.5, 0, 0), to(2.5, 0, 5);
    // Bisection on feasibility between the last feasible and the first infeasible point.
    auto feasible = [&](double s) {
      return core::evaluate_point(ctx.robot, from + s / (to - from).norm() * (to - from), ctx.options)
          .feasible();
    };
    double lo = 0.0, hi = (to - from).norm();
    REQUIRE(feasible(lo));
    REQUIRE_FALSE(feasible(hi));
    for (int i = 0; i < 40; ++i) (feasible(0.5 * (lo + hi)) ? lo : hi) = 0.5 * (lo + hi);
    const double reached = summary["reached_length"];
    CHECK(std::abs(reached - lo) <= summary["spacing"].get<double>() + 1e-9);
    CHECK(summary["min_error"].get<double>() < summary["max_error"].get<double>());
    CHECK(std::filesystem::exists("test_out/path/path.csv"));
  }
}

TEST_CASE("Volume by cell counting: a ball and a box of known volume", "[studies][volume]") {
  double cell = 0.0;
  const core::GridSpec grid = studies::cell_grid(Vec3(-1, -1, -1), Vec3(1, 1, 1), 0.02, &cell);
  CHECK(grid.n == std::array<int, 3>{100, 100, 100});
  std::vector<studies::PointRecord> ball, box;
  for (const Vec3& p : grid.nodes()) {
    studies::PointRecord r;
    r.p_des = p;
    r.error = p.norm();  // "error" = distance to the centre: V_L(lim) is the ball of radius lim
    r.status = studies::PointStatus::kConverged;
    ball.push_back(r);
    r.error = p.cwiseAbs().maxCoeff();  // V_L(lim) is the cube of side 2 lim
    box.push_back(r);
  }
  CHECK(studies::limited_volume(ball, cell, 0.8) == Approx(4.0 / 3.0 * M_PI * 0.512).epsilon(0.005));
  CHECK(studies::limited_volume(box, cell, 0.5) == Approx(1.0).epsilon(1e-9));
  // Infeasible cells never count.
  for (auto& r : ball) r.status = studies::PointStatus::kOverTension;
  CHECK(studies::limited_volume(ball, cell, 10.0) == 0.0);
}

TEST_CASE("RW_max: the largest all-feasible box of a synthetic set", "[studies][workspace]") {
  core::GridSpec grid = core::grid_over_box(Vec3(0, 0, 0), Vec3(1, 2, 3), 0.1);
  REQUIRE(grid.n == std::array<int, 3>{11, 21, 31});
  // Two overlapping boxes: [0.2,0.9]x[0.1,1.0]x[0,3] (1.89 m^3) and [0,1]x[0,2]x[1,2] (2 m^3).
  std::vector<std::uint8_t> mask(grid.size());
  for (std::size_t i = 0; i < grid.size(); ++i) {
    const Vec3 p = grid.node(i);
    const bool a = p.x() > 0.19 && p.x() < 0.91 && p.y() > 0.09 && p.y() < 1.01;
    const bool b = p.z() > 0.99 && p.z() < 2.01;
    mask[i] = a || b;
  }
  const auto box = core::largest_box(grid, mask);
  REQUIRE(box);
  const core::AxisBox found = core::to_axis_box(grid, *box);
  CHECK(found.volume() == Approx(2.0));
  CHECK((found.min - Vec3(0, 0, 1)).norm() < 1e-9);
  CHECK((found.max - Vec3(1, 2, 2)).norm() < 1e-9);
  std::fill(mask.begin(), mask.end(), 0);
  CHECK_FALSE(core::largest_box(grid, mask));
}

TEST_CASE("RW_max: equals a brute-force search on random sets", "[studies][workspace]") {
  core::GridSpec grid;
  grid.n = {6, 5, 4};
  grid.spacing = Vec3(0.3, 0.5, 0.7);
  for (std::uint64_t seed = 0; seed < 30; ++seed) {
    std::vector<std::uint8_t> mask(grid.size());
    for (std::size_t i = 0; i < mask.size(); ++i) mask[i] = core::keyed_uniform(seed, i, 0) < 0.85;
    double brute = 0.0;
    for (int x0 = 0; x0 < 6; ++x0) for (int x1 = x0; x1 < 6; ++x1)
    for (int y0 = 0; y0 < 5; ++y0) for (int y1 = y0; y1 < 5; ++y1)
    for (int z0 = 0; z0 < 4; ++z0) for (int z1 = z0; z1 < 4; ++z1) {
      bool all = true;
      for (int i = x0; i <= x1 && all; ++i) for (int j = y0; j <= y1 && all; ++j)
        for (int k = z0; k <= z1 && all; ++k) all = mask[grid.index(i, j, k)];
      if (all) brute = std::max(brute, (x1 - x0) * 0.3 * (y1 - y0) * 0.5 * (z1 - z0) * 0.7);
    }
    const auto box = core::largest_box(grid, mask);
    INFO("seed " << seed);
    CHECK((box ? core::to_axis_box(grid, *box).volume() : 0.0) == Approx(brute));
  }
}

TEST_CASE("Section 3 studies: bad input is rejected clearly", "[studies]") {
  const studies::StudyContext ctx = context("cdpr4", core::Joint::kSR, "test_out/bad");
  studies::PlaneSettings plane;
  plane.z = 6.0;
  CHECK_THROWS_WITH(studies::run_plane_study(ctx, plane), Contains("plane z = 6 m is outside the frame"));
  plane.z = 2.5;
  plane.n = 1;
  CHECK_THROWS_WITH(studies::run_plane_study(ctx, plane), Contains("plane grid n = 1 must be at least 2"));
  studies::VolumeSettings volume;
  volume.limits = {0.05, -0.1};
  CHECK_THROWS_WITH(studies::run_volume_study(ctx, volume), Contains("--limit = -0.1 m must be >= 0"));
  volume.limits = {};
  CHECK_THROWS_WITH(studies::run_volume_study(ctx, volume), Contains("at least one --limit"));
  CHECK_THROWS_WITH(studies::cell_grid(Vec3(0, 0, 0), Vec3(1, 1, 1), 0.0, nullptr),
                    Contains("spacing = 0 m must be > 0"));
  CHECK_THROWS_WITH(studies::cell_grid(Vec3(0, 0, 0), Vec3(1, 0, 1), 0.1, nullptr),
                    Contains("empty on axis y"));
  studies::PathSettings path;
  path.from = path.to = Vec3(0, 0, 1);
  CHECK_THROWS_WITH(studies::run_path_study(ctx, path), Contains("the path is empty"));
  path.to = Vec3(0, 0, 2);
  path.spacing = -1;
  CHECK_THROWS_WITH(studies::run_path_study(ctx, path), Contains("path spacing = -1 m must be > 0"));
  studies::StudyContext custom = ctx;
  custom.robot.name = "lab";
  CHECK_THROWS_WITH(studies::run_path_study(custom, {}), Contains("has no default path"));
}
