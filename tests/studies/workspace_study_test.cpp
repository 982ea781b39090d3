// RW_max: the largest all-feasible box, against synthetic sets and a brute force.
#include <catch2/catch.hpp>

#include "core/robot/random_points.hpp"
#include "core/workspace/largest_box.hpp"
#include "engine/stage_cache.hpp"
#include "studies/index/global_index.hpp"
#include "studies/workspace/workspace_study.hpp"
#include "tests/studies/study_test_context.hpp"
#include "tests/temp_dir.hpp"

using namespace cdpr;
using Catch::Matchers::Contains;
using core::Vec3;

namespace {

// CDPR4 with SR pulleys, a stage cache in the test's folder and its evaluations counted in `report`.
studies::StudyContext cached_context(const test::TempDir& dir, engine::EngineReport* report) {
  studies::StudyContext ctx = test::study_context("cdpr4", core::Joint::kSR, dir.path().string());
  ctx.stages = std::make_shared<engine::StageCache>(dir.file("stages.json"), false);
  ctx.engine.report = report;
  return ctx;
}

const studies::WorkspaceSettings kEveryNode{0.5, core::BoxShape::kFree, studies::RwSearch::kExhaustive};

}  // namespace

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

TEST_CASE("Workspace study: a cached stage gives the same workspace, bad spacing refused", "[studies][workspace]") {
  const test::TempDir dir;
  engine::EngineReport report;
  const studies::StudyContext ctx = cached_context(dir, &report);
  const studies::Workspace first = studies::compute_workspace(ctx, kEveryNode);
  CHECK(report.evaluated == first.grid.size());
  report.evaluated = 0;
  const studies::Workspace again = studies::compute_workspace(ctx, kEveryNode);  // from the cache: no evaluation
  CHECK(report.evaluated == 0);
  REQUIRE(first.rw_max);
  REQUIRE(again.rw_max);
  CHECK(first.rw_max->min == again.rw_max->min);
  CHECK(first.rw_max->max == again.rw_max->max);
  CHECK(first.counts.by_status == again.counts.by_status);
  CHECK(first.grid.n == again.grid.n);
  CHECK(first.counts.total() == first.grid.size());
  CHECK_THROWS_WITH(studies::validate(ctx, {0.0}), Contains("--spacing = 0 m must be > 0"));
  CHECK_THROWS_WITH(studies::validate(ctx, {1e-4}), Contains("workspace grid at 0.0001 m spacing has"));
}

TEST_CASE("RW_max: the column search finds the exhaustive search's box on random robots", "[studies][workspace]") {
  const test::TempDir dir;
  for (std::uint64_t seed = 0; seed < 8; ++seed) {
    const auto u = [&](int draw) { return core::keyed_uniform(seed, 7, static_cast<std::uint64_t>(draw)); };
    studies::StudyContext ctx = test::study_context(seed % 2 ? "cdpr3" : "cdpr4", u(0) < 0.5 ? core::Joint::kSR : core::Joint::kDR,
                                                    dir.path().string());
    ctx.robot.pulley.lever_arm = 0.05 + 0.15 * u(1);
    ctx.robot.pulley.radius = ctx.robot.pulley.lever_arm * (0.2 + 0.75 * u(2));
    ctx.robot.platform_mass = 100 + 400 * u(3);
    const core::Vec3 shift = 0.3 * core::Vec3(u(4) - 0.5, u(5) - 0.5, 0.0);  // each winch stays below its pulley
    for (core::Vec3& a : ctx.robot.pulleys) a += shift;
    for (core::Vec3& c : ctx.robot.winches) c += shift;
    ctx.options.model.strict = u(6) < 0.5;
    INFO("seed " << seed << ", " << ctx.configuration() << ", h " << ctx.robot.pulley.lever_arm << ", r_p "
                 << ctx.robot.pulley.radius << ", strict " << ctx.options.model.strict);
    const studies::Workspace every =
        studies::compute_workspace(ctx, {0.2, core::BoxShape::kFree, studies::RwSearch::kExhaustive});
    const studies::Workspace columns = studies::compute_workspace(ctx, {0.2, core::BoxShape::kFree, studies::RwSearch::kColumns});
    CHECK(columns.search == studies::RwSearch::kColumns);
    REQUIRE(every.rw_max.has_value() == columns.rw_max.has_value());
    if (!every.rw_max) continue;
    CHECK(columns.rw_max->min == every.rw_max->min);
    CHECK(columns.rw_max->max == every.rw_max->max);
    CHECK(columns.solves * 2 < every.solves);
    CHECK(every.solves == every.counts.total() - every.counts.of(studies::PointStatus::kOutsideFrame));
  }
}

TEST_CASE("Workspace study: the column search only on robots that hang below their pulleys", "[studies][workspace]") {
  // CDPR4 with its ceiling given (at its pulleys, the same frame): no longer taken to hang in
  // columns, so every node is solved; the box is the column search's all the same.
  const test::TempDir dir;
  studies::StudyContext hanging = test::study_context("cdpr4", core::Joint::kSR, dir.file("hanging"));
  studies::StudyContext given = test::study_context("cdpr4", core::Joint::kSR, dir.file("given"));
  given.robot.ceiling = 5.0;
  const studies::WorkspaceSettings columns{0.5, core::BoxShape::kFree, studies::RwSearch::kColumns};
  const studies::Workspace a = studies::compute_workspace(hanging, columns);
  const studies::Workspace b = studies::compute_workspace(given, columns);
  CHECK(a.search == studies::RwSearch::kColumns);
  CHECK(b.search == studies::RwSearch::kExhaustive);
  REQUIRE(a.rw_max);
  REQUIRE(b.rw_max);
  CHECK(a.rw_max->min == b.rw_max->min);
  CHECK(a.rw_max->max == b.rw_max->max);
  CHECK(b.solves > a.solves);
}

TEST_CASE("Stage cache: a workspace or an index of another name with the same key is reused, another robot's never",
          "[studies][workspace][stage]") {
  const test::TempDir dir;
  engine::EngineReport report;
  const studies::StudyContext ctx = cached_context(dir, &report);
  const studies::Workspace first = studies::compute_workspace(ctx, kEveryNode, "rw_max_of_a_plan");
  report.evaluated = 0;
  const studies::Workspace again = studies::compute_workspace(ctx, kEveryNode, "rw_max_of_another_study");
  CHECK(report.evaluated == 0);  // reused: the same model and search under another name
  REQUIRE(first.rw_max);
  REQUIRE(again.rw_max);
  CHECK(first.rw_max->min == again.rw_max->min);
  CHECK(first.rw_max->max == again.rw_max->max);

  const core::AxisBox box{*first.rw_max};
  const studies::IndexSettings index{studies::IndexRule::kGrid, 512, 4, 64};
  const studies::GlobalIndex a = studies::global_index(ctx, box, index, "index_here");
  report.evaluated = 0;
  const studies::GlobalIndex b = studies::global_index(ctx, box, index, "index_there");
  CHECK(report.evaluated == 0);
  CHECK(a.index == b.index);

  studies::StudyContext other = ctx.with_robot(ctx.robot);
  other.robot.pulley.lever_arm = 0.12;  // another design: another key
  const studies::GlobalIndex c = studies::global_index(other, box, index, "index_there");
  CHECK(report.evaluated > 0);
  CHECK(c.index != a.index);
}
