// The plane study: aggregates against the records, the cache codec round trip, bad input.
#include <catch2/catch.hpp>

#include <algorithm>

#include "studies/plane/plane_output.hpp"
#include "studies/plane/plane_codec.hpp"
#include "studies/plane/plane_study.hpp"
#include "tests/studies/study_test_context.hpp"
#include "tests/temp_dir.hpp"

using namespace cdpr;
using Catch::Matchers::Contains;

TEST_CASE("Plane study: extremes and centre are those of the feasible records", "[studies][plane]") {
  const test::TempDir dir;
  const studies::StudyContext ctx = test::study_context("cdpr4", core::Joint::kDR, dir.path().string());
  const studies::PlaneResult result = studies::compute_plane(ctx, {2.5, 21});
  const studies::PlaneSummary& s = result.summary;
  REQUIRE(result.records.size() == 21u * 21u);
  double lo = INFINITY, hi = -INFINITY;
  std::size_t feasible = 0;
  for (const studies::PointRecord& r : result.records) {
    if (!r.feasible()) continue;
    ++feasible;
    lo = std::min(lo, r.error);
    hi = std::max(hi, r.error);
  }
  CHECK(s.counts.feasible() == feasible);
  CHECK(*s.min_error == lo);
  CHECK(*s.max_error == hi);
  // The centre node (0, 0) is on this grid: its error is the centre error.
  CHECK(*s.centre_error == result.records[s.grid.index(10, 10, 0)].error);
  std::size_t in_sets = 0;
  for (const auto& entry : s.chosen_sets) in_sets += entry.second;
  CHECK(in_sets == feasible);

  studies::PlaneSummary decoded;
  engine::cache_decode(engine::cache_encode(s), &decoded);
  CHECK(studies::plane_summary_json(decoded) == studies::plane_summary_json(s));
  REQUIRE(decoded.node_errors.size() == s.node_errors.size());
  for (std::size_t i = 0; i < s.node_errors.size(); ++i) {
    CHECK((std::isnan(s.node_errors[i]) ? std::isnan(decoded.node_errors[i]) : decoded.node_errors[i] == s.node_errors[i]));
  }
}

TEST_CASE("Plane study: bad input is rejected before any work", "[studies][plane]") {
  const test::TempDir dir;
  const studies::StudyContext ctx = test::study_context("cdpr4", core::Joint::kSR, dir.path().string());
  CHECK_THROWS_WITH(studies::plane_grid(ctx, {6.0, 101}), Contains("plane z = 6 m is outside the frame"));
  CHECK_THROWS_WITH(studies::plane_grid(ctx, {NAN, 101}), Contains("plane z = nan m is outside the frame"));
  CHECK_THROWS_WITH(studies::plane_grid(ctx, {2.5, 1}), Contains("plane grid n = 1 must be at least 2"));
  CHECK_THROWS_WITH(studies::plane_grid(ctx, {2.5, 100000000}),
                    Contains("plane grid 100000000 x 100000000 has 1e+16 points") && Contains("budget"));
}
