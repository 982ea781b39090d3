// The study engine: determinism across thread counts, resume after an interruption.
#include <catch2/catch.hpp>

#include <cstring>
#include <filesystem>
#include <fstream>

#include "core/random_points.hpp"
#include "studies/engine/evaluate_points.hpp"
#include "studies/engine/interruption.hpp"

using namespace cdpr;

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

bool bitwise_equal(const std::vector<studies::PointRecord>& a,
                   const std::vector<studies::PointRecord>& b) {
  return a.size() == b.size() &&
         std::memcmp(a.data(), b.data(), a.size() * sizeof(studies::PointRecord)) == 0;
}

}  // namespace

TEST_CASE("Engine: results are bitwise identical with 1 and 2 threads", "[studies][engine]") {
  const auto points = mixed_points();
  studies::EngineOptions one, two;
  one.threads = 1;
  two.threads = 2;
  one.chunk_size = two.chunk_size = 64;
  const auto a = studies::evaluate_points(cdpr4_sr(), points, {}, one);
  const auto b = studies::evaluate_points(cdpr4_sr(), points, {}, two);
  CHECK(bitwise_equal(a, b));
  const auto counts = studies::count_statuses(a);
  CHECK(counts.by_status[static_cast<int>(studies::PointStatus::kOutsideFrame)] == 1);
  CHECK(counts.by_status[static_cast<int>(studies::PointStatus::kOverTension)] >= 1);
  CHECK(counts.total() == points.size());
}

TEST_CASE("Engine: an interrupted run resumes without losing work and ends identical",
          "[studies][engine]") {
  const auto points = mixed_points();
  const std::string path = "engine_test_checkpoint.bin";
  std::filesystem::remove(path);
  studies::EngineOptions plain;
  plain.chunk_size = 100;
  const auto reference = studies::evaluate_points(cdpr4_sr(), points, {}, plain);

  studies::EngineOptions interrupted = plain;
  interrupted.checkpoint = path;
  interrupted.interrupt_after_chunks = 5;
  interrupted.threads = 2;
  CHECK_THROWS_AS(studies::evaluate_points(cdpr4_sr(), points, {}, interrupted),
                  studies::Interrupted);
  CHECK_FALSE(studies::interrupt_requested());
  const auto size_after_stop = std::filesystem::file_size(path);
  CHECK(size_after_stop > 5 * 100 * sizeof(studies::PointRecord));

  // A kill in the middle of a write leaves a torn block: cut the last block short; it must
  // be dropped (and evaluated again), the blocks before it kept.
  std::filesystem::resize_file(path, size_after_stop - 50);

  studies::EngineOptions resumed = plain;
  resumed.checkpoint = path;
  resumed.resume = true;
  resumed.threads = 1;
  studies::EngineReport report;
  resumed.report = &report;
  const auto finished = studies::evaluate_points(cdpr4_sr(), points, {}, resumed);
  CHECK(bitwise_equal(finished, reference));
  // The finished chunks were read back, not recomputed; the torn one was recomputed.
  CHECK(report.resumed_points >= 4 * 100);
  CHECK(report.resumed_points % 100 == 0);
  CHECK(report.resumed_points + report.evaluated_points == points.size());
  CHECK(report.evaluated_points > 0);

  // A checkpoint of other inputs is refused, not mixed in.
  auto other = points;
  other[0].x() += 0.01;
  CHECK_THROWS_WITH(studies::evaluate_points(cdpr4_sr(), other, {}, resumed),
                    Catch::Matchers::Contains("belongs to a different study"));
  std::filesystem::remove(path);
}

TEST_CASE("Engine: bad settings are rejected", "[studies][engine]") {
  studies::EngineOptions bad;
  bad.threads = -1;
  CHECK_THROWS_WITH(studies::evaluate_points(cdpr4_sr(), mixed_points(), {}, bad),
                    Catch::Matchers::Contains("--threads = -1"));
}
