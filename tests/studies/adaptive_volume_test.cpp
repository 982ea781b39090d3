// The adaptive volume rule against counting every cell on the §3 robots: V_L and R_V at the
// limits within 0.2 % of the count, the statuses alike, far fewer cells solved, the same bits
// whatever the threads, and bad settings refused.
#include <catch2/catch.hpp>

#include <cstring>

#include "studies/volume/volume_options.hpp"
#include "studies/volume/volume_study.hpp"
#include "tests/sanitized.hpp"
#include "tests/studies/study_test_context.hpp"
#include "tests/temp_dir.hpp"

using namespace cdpr;
using Catch::Matchers::Contains;

namespace {

studies::VolumeSettings rule_settings(studies::VolumeRule rule) {
  studies::VolumeSettings s;
  s.limits = {0.05, 0.15};
  s.spacing = test::sized(0.12, 0.2);
  s.convergence_check = false;
  s.write_csv = false;
  s.rule = rule;
  return s;
}

bool same_bits(const std::vector<studies::CellValue>& a, const std::vector<studies::CellValue>& b) {
  if (a.size() != b.size()) return false;
  for (std::size_t i = 0; i < a.size(); ++i) {
    if (std::memcmp(&a[i].error, &b[i].error, sizeof(double)) != 0 ||
        std::memcmp(&a[i].orientation_error, &b[i].orientation_error, sizeof(double)) != 0 || a[i].status != b[i].status ||
        a[i].solved != b[i].solved) {
      return false;
    }
  }
  return true;
}

}  // namespace

TEST_CASE("Adaptive volume rule: within 0.2 % of the count on the paper's four robots", "[studies][volume]") {
  const test::TempDir dir;
  for (const char* preset : {"cdpr3", "cdpr4"}) {
    for (core::Joint joint : {core::Joint::kSR, core::Joint::kDR}) {
      const studies::StudyContext ctx = test::study_context(preset, joint, dir.file(preset));
      INFO(ctx.configuration());
      const studies::VolumeResult count = studies::compute_volume(ctx, rule_settings(studies::VolumeRule::kCount));
      const studies::VolumeResult adaptive = studies::compute_volume(ctx, rule_settings(studies::VolumeRule::kAdaptive));
      const studies::VolumeSummary &c = count.summary, &a = adaptive.summary;
      for (std::size_t i = 0; i < c.limits.size(); ++i) {
        INFO("limit " << c.limits[i].limit);
        CHECK(std::abs(a.limits[i].R_V - c.limits[i].R_V) <= 0.002 * c.limits[i].R_V);
        // The estimate says how far the fill may be off; the count lies within a few of it.
        REQUIRE(a.rule.check->volume_error(i, a.cell.prod()).has_value());
        const double estimate = *a.rule.check->volume_error(i, a.cell.prod()) / a.V_T;
        CHECK(std::abs(a.limits[i].R_V - c.limits[i].R_V) <= 3.0 * estimate + 0.002 * c.limits[i].R_V);
      }
      CHECK(a.feasible_volume == Approx(c.feasible_volume).epsilon(0.002));
      CHECK(a.counts.total() == c.counts.total());
      // Outside the frame is geometry: the fill never guesses it (CDPR3's triangle reaches into
      // blocks between solved cells outside it).
      CHECK(a.counts.of(studies::PointStatus::kOutsideFrame) == c.counts.of(studies::PointStatus::kOutsideFrame));
      CHECK(a.V_T_counted == c.V_T_counted);
      CHECK(c.rule.solved == count.field.values.size());
      // The point of the rule: at these coarse cells it saves little (the boundaries are a large
      // share of the cells); at the paper's 5 cm it solves 24-51 % of them (cdpr bench volume).
      CHECK(a.rule.solved < c.rule.solved);
      CHECK(a.rule.check->checked > 0);
      CHECK(adaptive.field.records.size() == a.rule.solved);  // volume.csv: the solved cells only
      for (std::size_t i = 0; i < c.curve.size(); ++i) CHECK(std::abs(a.curve[i].second - c.curve[i].second) < 0.01);
    }
  }
}

TEST_CASE("Adaptive volume rule: grids of one or two cells on an axis, and the first level", "[studies][volume]") {
  const test::TempDir dir;
  const studies::StudyContext ctx = test::study_context("cdpr4", core::Joint::kDR, dir.path().string());
  const studies::AdaptiveRule rule = studies::adaptive_rule(rule_settings(studies::VolumeRule::kAdaptive));
  for (const std::array<int, 3>& n : {std::array<int, 3>{1, 1, 1}, {13, 2, 1}, {2, 9, 17}, {33, 5, 2}}) {
    core::GridSpec grid;
    grid.n = n;
    grid.spacing = core::Vec3(5.0 / n[0], 5.0 / n[1], 5.0 / n[2]);
    grid.origin = core::Vec3(-2.5, -2.5, 0.0) + 0.5 * grid.spacing;
    INFO(n[0] << " x " << n[1] << " x " << n[2]);
    const studies::CellField count = studies::counted_field(ctx, "count", grid);
    studies::AdaptiveCheck check;
    const studies::CellField adaptive = studies::adaptive_field(ctx, "adaptive", grid, rule, &check);
    REQUIRE(adaptive.values.size() == grid.size());
    for (std::size_t i = 0; i < grid.size(); ++i) {
      CHECK(adaptive.values[i].status == count.values[i].status);
      // Solved in another order, from other neighbours: the same pose within the warm starts' 1e-9 m.
      if (adaptive.values[i].solved && count.values[i].feasible()) {
        CHECK(std::abs(adaptive.values[i].error - count.values[i].error) <= 1e-9);
      }
    }
    CHECK(check.filled + adaptive.solved() == grid.size());
  }
  // At the first level every leaf is small; each filled one is still checked.
  studies::AdaptiveRule first = rule;
  first.coarse_level = 1;
  double cell = 0.0;
  const core::GridSpec grid = studies::cell_grid(core::Vec3(-2, -2, 0.2), core::Vec3(2, 2, 2.2), 0.1, &cell);
  studies::AdaptiveCheck check;
  studies::adaptive_field(ctx, "first", grid, first, &check);
  CHECK(check.filled > 0);
  CHECK(check.checked > 0);
  CHECK(check.volume_error(0, cell).has_value());
}

TEST_CASE("Adaptive volume rule: the same bits whatever the threads", "[studies][volume]") {
  const test::TempDir dir;
  studies::StudyContext one = test::study_context("cdpr4", core::Joint::kDR, dir.file("one"));
  one.engine.threads = 1;
  studies::StudyContext two = test::study_context("cdpr4", core::Joint::kDR, dir.file("two"));
  two.engine.threads = 2;
  const studies::VolumeSettings s = rule_settings(studies::VolumeRule::kAdaptive);
  const studies::VolumeResult a = studies::compute_volume(one, s), b = studies::compute_volume(two, s);
  CHECK(same_bits(a.field.values, b.field.values));
  CHECK(a.summary.rule.solved == b.summary.rule.solved);
}

TEST_CASE("Adaptive volume rule: bad settings are refused before any work", "[studies][volume]") {
  const test::TempDir dir;
  const studies::StudyContext ctx = test::study_context("cdpr4", core::Joint::kSR, dir.path().string());
  studies::VolumeSettings s = rule_settings(studies::VolumeRule::kAdaptive);
  s.coarse_level = 0;
  CHECK_THROWS_WITH(studies::validate(ctx, s), Contains("level = 0 must lie in [1, 10]"));
  s.coarse_level = 3;
  s.spread = 0.0;
  CHECK_THROWS_WITH(studies::validate(ctx, s), Contains("spread = 0 m"));
  CHECK_THROWS_WITH(studies::parse_volume_rule("counting"), Contains("counting") && Contains("adaptive"));
}
