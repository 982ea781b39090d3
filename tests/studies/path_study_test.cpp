// The path study: the reached length against a bisection, outputs, bad input.
#include <catch2/catch.hpp>

#include <filesystem>

#include "studies/path/path_output.hpp"
#include "studies/path/path_study.hpp"
#include "tests/studies/study_test_context.hpp"
#include "tests/temp_dir.hpp"

using namespace cdpr;
using Catch::Matchers::Contains;
using core::Vec3;

TEST_CASE("Path study: the reached length matches a bisection with evaluate_point", "[studies][path]") {
  const test::TempDir dir;
  for (core::Joint joint : {core::Joint::kSR, core::Joint::kDR}) {
    const studies::StudyContext ctx = test::study_context("cdpr4", joint, dir.file(core::to_string(joint)));
    const Vec3 from(-2.5, 0, 0), to(2.5, 0, 5);
    const studies::PathResult result = studies::compute_path(ctx, {from, to, 0.01});
    studies::write_path(ctx, result, studies::path_summary_json(result.summary));
    // Bisection on feasibility between the last feasible and the first infeasible point.
    auto feasible = [&](double s) {
      return core::evaluate_point(ctx.robot, from + s / (to - from).norm() * (to - from), ctx.options).feasible();
    };
    double lo = 0.0, hi = (to - from).norm();
    REQUIRE(feasible(lo));
    REQUIRE_FALSE(feasible(hi));
    for (int i = 0; i < 40; ++i) (feasible(0.5 * (lo + hi)) ? lo : hi) = 0.5 * (lo + hi);
    const studies::PathSummary& s = result.summary;
    CHECK(std::abs(s.reached_from + s.reached_length - lo) <= s.spacing + 1e-9);
    REQUIRE(s.min_error);
    CHECK(*s.min_error < *s.max_error);
    CHECK(s.counts.total() == s.points);
    CHECK(std::filesystem::exists(ctx.out_dir + "/path.csv"));
    CHECK(std::filesystem::exists(ctx.out_dir + "/summary.json"));
  }
}

TEST_CASE("Path study: bad input is rejected clearly", "[studies][path]") {
  const test::TempDir dir;
  const studies::StudyContext ctx = test::study_context("cdpr4", core::Joint::kSR, dir.path().string());
  CHECK_THROWS_WITH(studies::validate(ctx, {Vec3(0, 0, 1), Vec3(0, 0, 1), 0.01}), Contains("the path is empty"));
  CHECK_THROWS_WITH(studies::validate(ctx, {Vec3(0, 0, 1), Vec3(0, 0, 2), -1}), Contains("path spacing = -1 m must be > 0"));
  CHECK_THROWS_WITH(studies::validate(ctx, {Vec3(0, 0, 1), Vec3(0, NAN, 2), 0.1}), Contains("must be finite points"));
  CHECK_THROWS_WITH(studies::validate(ctx, {Vec3(0, 0, 1), Vec3(0, 0, 2), 1e-12}), Contains("budget"));
  CHECK_THROWS_WITH(studies::segment_points(Vec3(0, 0, 1), Vec3(0, 0, 2), 0.0, nullptr), Contains("must be > 0"));
}

TEST_CASE("Path study: the reached part is the longest unbroken feasible run", "[studies][path]") {
  std::vector<studies::PointRecord> records(12);
  for (int i : {1, 2, 4, 5, 6, 8, 9, 10}) records[i].status = studies::PointStatus::kConverged;
  const studies::ReachedPart part = studies::reached_part(records);
  CHECK(part.any);
  CHECK(part.first == 4);  // 4-6 and 8-10 are equally long: the first
  CHECK(part.last == 6);
  CHECK(part.runs == 3);
  records[11].status = studies::PointStatus::kConverged;
  CHECK(studies::reached_part(records).first == 8);
  CHECK_FALSE(studies::reached_part(std::vector<studies::PointRecord>(3)).any);
}
