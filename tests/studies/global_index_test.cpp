// The global index by its two rules: the grid (the paper's mean) and the surrogate integral,
// against an independent Monte Carlo mean, the standard model, and their own refinement.
#include <catch2/catch.hpp>

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

#include "core/three_cable/cable_sets.hpp"
#include "core/robot/random_points.hpp"
#include "studies/index/global_index.hpp"
#include "tests/studies/study_test_context.hpp"
#include "tests/temp_dir.hpp"

using namespace cdpr;
using Catch::Matchers::Contains;
using core::Vec3;

namespace {

const core::AxisBox kBox{Vec3(-1.5, -1.2, 0.5), Vec3(1.2, 1.5, 3.5)};

studies::IndexSettings surrogate(int cells, int samples = 256) {
  return {studies::IndexRule::kSurrogate, 0, cells, samples};
}

// The mean error over the feasible points of n uniform random points of the box, and its
// standard error: the index's definition, computed point by point with evaluate_point.
std::pair<double, double> monte_carlo_mean(const studies::StudyContext& ctx, const core::AxisBox& box, std::size_t n) {
  double sum = 0.0, sum2 = 0.0;
  std::size_t feasible = 0;
  for (std::size_t i = 0; i < n; ++i) {
    Vec3 p;
    for (int k = 0; k < 3; ++k) p[k] = box.min[k] + (box.max[k] - box.min[k]) * core::keyed_uniform(42, i, k);
    const core::PointResult r = core::evaluate_point(ctx.robot, p, ctx.options);
    if (!r.feasible()) continue;
    sum += r.chosen().error;
    sum2 += r.chosen().error * r.chosen().error;
    ++feasible;
  }
  const double mean = sum / static_cast<double>(feasible);
  const double variance = sum2 / static_cast<double>(feasible) - mean * mean;
  return {mean, std::sqrt(variance / static_cast<double>(feasible))};
}

}  // namespace

TEST_CASE("Global index: the surrogate integral agrees with a Monte Carlo mean", "[studies][index]") {
  const test::TempDir dir;
  for (core::Joint joint : {core::Joint::kSR, core::Joint::kDR}) {
    studies::StudyContext ctx = test::study_context("cdpr4", joint, dir.path().string());
    ctx.options.model.strict = true;
    const studies::GlobalIndex fast = studies::global_index(ctx, kBox, surrogate(6), "fast");
    const auto [mean, standard_error] = monte_carlo_mean(ctx, kBox, 3000);
    INFO(ctx.configuration() << ": surrogate " << fast.index << " +- " << fast.error << ", Monte Carlo " << mean
                             << " +- " << standard_error);
    CHECK(std::abs(fast.index - mean) < 4 * standard_error + fast.error);
    CHECK(fast.error < 1e-3);  // m: the estimate itself is small at K = 6 on this box
    CHECK(fast.set_solves >= fast.solves);
    CHECK(fast.solves <= 13 * 13 * 13);
  }
}

TEST_CASE("Global index: the surrogate's error estimate bounds its distance to a finer lattice", "[studies][index]") {
  const test::TempDir dir;
  studies::StudyContext ctx = test::study_context("cdpr4", core::Joint::kSR, dir.path().string());
  ctx.options.model.strict = true;
  const studies::GlobalIndex coarse = studies::global_index(ctx, kBox, surrogate(4), "coarse");
  const studies::GlobalIndex fine = studies::global_index(ctx, kBox, surrogate(12), "fine");
  INFO("K = 4: " << coarse.index << " +- " << coarse.error << "; K = 12: " << fine.index << " +- " << fine.error);
  CHECK(std::abs(coarse.index - fine.index) <= coarse.error);
  CHECK(fine.error < coarse.error);
}

TEST_CASE("Global index: zero for the standard model, the same bits for any thread count", "[studies][index]") {
  const test::TempDir dir;
  studies::StudyContext ctx = test::study_context("cdpr4", core::Joint::kNone, dir.path().string());
  ctx.robot.pulley = {core::Joint::kNone, 0.0, 0.0};
  ctx.options.model.elastic = false;
  for (const studies::IndexSettings& settings : {studies::IndexSettings{studies::IndexRule::kGrid, 1000}, surrogate(4)}) {
    const studies::GlobalIndex g = studies::global_index(ctx, kBox, settings, "standard");
    CHECK(g.index < 1e-9);
    CHECK(g.error < 1e-9);
    CHECK(g.feasible > 0);
  }
  ctx = test::study_context("cdpr4", core::Joint::kDR, dir.path().string());
  ctx.engine.threads = 1;
  const studies::GlobalIndex one = studies::global_index(ctx, kBox, surrogate(4), "one");
  ctx.engine.threads = 2;
  const studies::GlobalIndex two = studies::global_index(ctx, kBox, surrogate(4), "two");
  CHECK(one.index == two.index);
  CHECK(one.error == two.error);
  CHECK(one.set_solves == two.set_solves);
}

TEST_CASE("Global index: bad settings refused with the value and the limit", "[studies][index]") {
  CHECK_THROWS_WITH(studies::validate(studies::IndexSettings{studies::IndexRule::kGrid, 7}),
                    Contains("--points = 7 must be at least 8"));
  for (int cells : {0, 5, 66}) {
    CHECK_THROWS_WITH(studies::validate(surrogate(cells)), Contains(fmt::format("--index-cells = {} must be even", cells)));
  }
  CHECK_THROWS_WITH(studies::validate(surrogate(4, 0)), Contains("--index-samples = 0 must be from 1"));
  CHECK_THROWS_WITH(studies::parse_index_rule("gauss"), Contains("\"gauss\" is not one of grid, surrogate, fast"));
  CHECK(studies::parse_index_rule("fast") == studies::IndexRule::kSurrogate);
  const test::TempDir dir;
  const studies::StudyContext ctx = test::study_context("cdpr4", core::Joint::kSR, dir.path().string());
  CHECK_THROWS_WITH(studies::global_index(ctx, kBox, surrogate(3), "bad"), Contains("--index-cells = 3"));
}

TEST_CASE("Cable sets: a set used at a point of a rectangle is a candidate of the rectangle", "[core][index]") {
  const core::Robot robot = core::preset_robot("cdpr4");
  const std::vector<core::CableSet> sets = core::all_cable_sets(robot);
  CHECK(sets.size() == 4);
  for (std::uint64_t r = 0; r < 200; ++r) {
    const auto u = [&](int k) { return -2.5 + 5.0 * core::keyed_uniform(5, r, static_cast<std::uint64_t>(k)); };
    const Eigen::Vector2d lo(std::min(u(0), u(1)), std::min(u(2), u(3)));
    const Eigen::Vector2d hi(lo.x() + 0.4 * core::keyed_uniform(6, r, 0), lo.y() + 0.4 * core::keyed_uniform(6, r, 1));
    std::vector<bool> used(sets.size(), false);
    for (int i = 0; i <= 10; ++i) {
      for (int j = 0; j <= 10; ++j) {
        const Vec3 p(lo.x() + (hi.x() - lo.x()) * i / 10, lo.y() + (hi.y() - lo.y()) * j / 10, 1.0);
        core::for_each_candidate_set(robot, p, [&](const core::CableSet& set) {
          used[static_cast<std::size_t>(std::find(sets.begin(), sets.end(), set) - sets.begin())] = true;
        });
      }
    }
    for (std::size_t s = 0; s < sets.size(); ++s) {
      if (used[s]) CHECK(core::candidate_in_rectangle(robot, sets[s], lo, hi));
    }
  }
  // A rectangle wholly on the far side of set A123's hypotenuse from its triangle.
  const core::CableSet a123{0, 1, 2};
  bool any_false = false;
  for (const core::CableSet& set : sets) any_false |= !core::candidate_in_rectangle(robot, set, {1.5, 1.5}, {2.4, 2.4});
  CHECK(any_false);
  CHECK(core::candidate_in_rectangle(robot, a123, {-0.1, -0.1}, {0.1, 0.1}));
}
