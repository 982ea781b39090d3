// Desired poses through the engine: bitwise identical across thread counts, every status.
#include <catch2/catch.hpp>

#include <cmath>
#include <cstring>

#include "core/every_cable/every_cable_equilibrium.hpp"
#include "core/robot/random_points.hpp"
#include "studies/evaluation/evaluate_points.hpp"
#include "studies/evaluation/status_counts.hpp"
#include "studies/index/global_index.hpp"
#include "studies/study_context.hpp"
#include "tests/temp_dir.hpp"

using namespace cdpr;
using Catch::Matchers::Contains;

namespace {

core::Robot cdpr4_sr() {
  core::Robot robot = core::preset_robot("cdpr4");
  robot.pulley = {core::Joint::kSR, 0.1, 0.0665};
  return robot;
}

// Points inside and outside the frame, so that every status path is exercised.
std::vector<core::Vec3> mixed_points() {
  std::vector<core::Vec3> points = core::random_frame_points(cdpr4_sr(), 1500, 77, 0.0);
  points.emplace_back(3.0, 0.0, 1.0);     // outside the frame
  points.emplace_back(2.5, 2.5, 2.0);     // under a pulley
  points.emplace_back(0.0, -2.45, 4.95);  // over tension
  return points;
}

}  // namespace

TEST_CASE("Point evaluation: bitwise identical with 1 and 2 threads, every status counted", "[studies][engine]") {
  const auto points = mixed_points();
  engine::EngineOptions one, two;
  one.threads = 1;
  two.threads = 2;
  one.chunk_size = two.chunk_size = 64;
  const auto a = studies::evaluate_points(cdpr4_sr(), points, {}, one);
  const auto b = studies::evaluate_points(cdpr4_sr(), points, {}, two);
  REQUIRE(a.size() == b.size());
  CHECK(std::memcmp(a.data(), b.data(), a.size() * sizeof(studies::PointRecord)) == 0);
  const auto counts = studies::count_statuses(a);
  CHECK(counts.of(studies::PointStatus::kOutsideFrame) == 1);
  CHECK(counts.of(studies::PointStatus::kOverTension) >= 1);
  CHECK(counts.of(studies::PointStatus::kInaccessible) >= 1);
  CHECK(counts.total() == points.size());
  // The record of a point is its evaluate_point result.
  for (std::size_t i = 0; i < 50; ++i) {
    const core::PointResult point = core::evaluate_point(cdpr4_sr(), points[i], {});
    const studies::PointRecord expected = studies::make_record(point);
    CHECK(std::memcmp(&expected, &a[i], sizeof expected) == 0);
  }
}

TEST_CASE("Point evaluation: the study key changes with every input", "[studies][engine]") {
  const auto points = mixed_points();
  const std::uint64_t key = studies::study_key(cdpr4_sr(), {}, points);
  core::Robot other = cdpr4_sr();
  other.cable.young_modulus *= 1.01;
  CHECK(studies::study_key(other, {}, points) != key);
  core::EvaluationOptions strict;
  strict.model.strict = true;
  CHECK(studies::study_key(cdpr4_sr(), strict, points) != key);
  auto moved = points;
  moved[7].z() += 1e-9;
  CHECK(studies::study_key(cdpr4_sr(), {}, moved) != key);
}

TEST_CASE("Engine: the all-cable model through the studies", "[studies][engine][all_cables]") {
  const test::TempDir dir;
  studies::StudyContext ctx;
  ctx.robot = core::preset_robot("cdpr4");
  ctx.out_dir = dir.path().string();
  ctx.options.model.cables = core::CableModel::kAll;
  const std::vector<core::Vec3> points = core::random_frame_points(ctx.robot, 50, 4);
  const std::vector<studies::PointRecord> records = ctx.evaluate("all", points);
  int feasible = 0;
  for (std::size_t i = 0; i < points.size(); ++i) {
    const core::EveryCableResult direct = core::solve_every_cable(ctx.robot, points[i], ctx.options);
    const studies::PointRecord expected = studies::make_record(direct);
    CHECK(std::memcmp(&records[i], &expected, sizeof(studies::PointRecord)) == 0);  // the same bits as cdpr point
    CHECK(studies::set_label(records[i]) == "all");
    feasible += records[i].feasible();
  }
  CHECK(feasible > 40);
  // The best3 records of the same points differ: the model is in the key and in the result.
  ctx.options.model.cables = core::CableModel::kBest3;
  CHECK(ctx.evaluate("best3", points)[0].error != records[0].error);
  // Both index rules work with every cable (tests/studies/every_cable_index_test.cpp).
  ctx.options.model.cables = core::CableModel::kAll;
  const core::AxisBox box{core::Vec3(-1, -1, 1), core::Vec3(1, 1, 3)};
  CHECK(std::isfinite(studies::global_index(ctx, box, {studies::IndexRule::kGrid, 27}, "grid").index));
  CHECK(std::isfinite(studies::global_index(ctx, box, {studies::IndexRule::kSurrogate, 0, 2, 16}, "fast").index));
}
