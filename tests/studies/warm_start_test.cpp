// Warm starts never change a result: along the grid lines, paths and planes of the paper's four
// robots every point has the status, the set and (within 1e-9 m) the pose of its cold solve,
// and the warm solves take fewer iterations; the same bits whatever the threads.
#include <catch2/catch.hpp>

#include <cmath>
#include <cstring>

#include "core/robot/frame.hpp"
#include "studies/evaluation/evaluate_points.hpp"
#include "studies/evaluation/rigid_record.hpp"
#include "studies/volume/volume_study.hpp"
#include "tests/sanitized.hpp"

using namespace cdpr;

namespace {

core::Robot paper_robot(const char* preset, core::Joint joint) {
  core::Robot robot = core::preset_robot(preset);
  robot.pulley = {joint, 0.1, 0.0665};
  return robot;
}

std::vector<studies::PointRecord> solve(const core::Robot& robot, const std::vector<core::Vec3>& points, bool warm,
                                        int threads = 0) {
  core::EvaluationOptions options;
  options.model.strict = true;
  engine::EngineOptions engine;
  engine.warm_starts = warm;
  engine.threads = threads;
  return studies::evaluate_points(robot, points, options, engine);
}

// The frame's cells at `spacing`, row by row (x fastest): the volume study's order.
std::vector<core::Vec3> frame_cells(const core::Robot& robot, double spacing) {
  const core::Frame frame(robot);
  return studies::cell_grid(frame.box_min(), frame.box_max(), spacing, nullptr).nodes();
}

}  // namespace

TEST_CASE("Warm starts: the cold solve's status, set and pose on the paper's four robots", "[studies][warm]") {
  for (const char* preset : {"cdpr3", "cdpr4"}) {
    for (core::Joint joint : {core::Joint::kSR, core::Joint::kDR}) {
      const core::Robot robot = paper_robot(preset, joint);
      INFO(preset << " " << core::to_string(joint));
      const std::vector<core::Vec3> points = frame_cells(robot, test::sized(0.15, 0.2));
      const auto cold = solve(robot, points, false), warm = solve(robot, points, true);
      std::size_t cold_iterations = 0, warm_iterations = 0, differ = 0;
      double largest = 0.0;
      for (std::size_t i = 0; i < points.size(); ++i) {
        differ += cold[i].status != warm[i].status || cold[i].set != warm[i].set;
        if (cold[i].feasible() && warm[i].feasible()) largest = std::max(largest, (cold[i].p - warm[i].p).norm());
        cold_iterations += static_cast<std::size_t>(cold[i].iterations);
        warm_iterations += static_cast<std::size_t>(warm[i].iterations);
      }
      CHECK(differ == 0);
      CHECK(largest <= 1e-9);
      CHECK(warm_iterations < cold_iterations);
    }
  }
}

TEST_CASE("Warm starts: the same bits whatever the threads", "[studies][warm]") {
  const core::Robot robot = paper_robot("cdpr4", core::Joint::kDR);
  const std::vector<core::Vec3> points = frame_cells(robot, 0.2);
  const auto one = solve(robot, points, true, 1), two = solve(robot, points, true, 2);
  REQUIRE(one.size() == two.size());
  CHECK(std::memcmp(one.data(), two.data(), one.size() * sizeof(studies::PointRecord)) == 0);
}

namespace {

// The records of CoGiRo's rigid platform with pulleys of `joint`, warm or cold, through the
// engine's rigid evaluation (the orientations, the tensions and R kept).
std::vector<studies::RigidRecord> solve_rigid(const core::Robot& robot, const std::vector<core::Vec3>& points,
                                              bool warm, int threads = 0) {
  core::EvaluationOptions options;
  engine::EngineOptions engine;
  engine.warm_starts = warm;
  engine.threads = threads;
  return studies::evaluate_rigid(robot, points, {}, options, engine);
}

constexpr double kWarmNeighbour = studies::kWarmNeighbour;

// The frame's cells at the neighbours' largest distance; under the sanitizers (10-30x slower)
// the 8 192 of the middle layers, whole grid lines still.
std::vector<core::Vec3> rigid_cells(const core::Robot& robot) {
  std::vector<core::Vec3> cells = frame_cells(robot, kWarmNeighbour);
  if (!test::kSanitized || cells.size() <= 8192) return cells;
  const auto middle = static_cast<std::ptrdiff_t>(cells.size() / 2 / engine::kWarmTile * engine::kWarmTile);
  return {cells.begin() + middle, cells.begin() + middle + 8192};
}

double rotation_gap(const studies::RigidRecord& a, const studies::RigidRecord& b) {
  double largest = 0.0;
  for (std::size_t k = 0; k < a.R.size(); ++k) largest = std::max(largest, std::abs(a.R[k] - b.R[k]));
  return largest;
}

}  // namespace

TEST_CASE("Warm starts: a rigid platform keeps the cold solve's status, pose and orientation", "[studies][warm][rigid]") {
  for (core::Joint joint : {core::Joint::kSR, core::Joint::kDR, core::Joint::kNone}) {
    core::Robot robot = core::preset_robot("cogiro");
    robot.pulley.joint = joint;
    if (joint == core::Joint::kNone) robot.pulley.lever_arm = robot.pulley.radius = 0.0;
    INFO(core::to_string(joint));
    const std::vector<core::Vec3> points = rigid_cells(robot);
    const auto cold = solve_rigid(robot, points, false), warm = solve_rigid(robot, points, true);
    std::size_t cold_iterations = 0, warm_iterations = 0, differ = 0, feasible = 0;
    double largest = 0.0, turned = 0.0;
    for (std::size_t i = 0; i < points.size(); ++i) {
      const studies::PointRecord &c = cold[i].cables.point, &w = warm[i].cables.point;
      differ += c.status != w.status;
      if (c.feasible() && w.feasible()) {
        ++feasible;
        largest = std::max(largest, (c.p - w.p).norm());
        turned = std::max(turned, rotation_gap(cold[i], warm[i]));
      }
      cold_iterations += static_cast<std::size_t>(c.iterations);
      warm_iterations += static_cast<std::size_t>(w.iterations);
    }
    CHECK(feasible > points.size() / 3);
    CHECK(differ == 0);
    CHECK(largest <= 1e-9);
    CHECK(turned <= 1e-9);
    CHECK(warm_iterations < cold_iterations);
  }
}

TEST_CASE("Warm starts: a rigid platform's bits whatever the threads and the chunks", "[studies][warm][rigid]") {
  const core::Robot robot = core::preset_robot("cogiro");
  const std::vector<core::Vec3> points = rigid_cells(robot);
  const auto one = solve_rigid(robot, points, true, 1);
  const auto same = [&](const std::vector<studies::RigidRecord>& other) {
    return other.size() == one.size() && std::memcmp(one.data(), other.data(), one.size() * sizeof(studies::RigidRecord)) == 0;
  };
  CHECK(same(solve_rigid(robot, points, true, 2)));
  for (std::size_t chunk : {engine::kWarmTile, std::size_t{4096}}) {  // automatic above: 1792 (256 sanitized)
    engine::EngineOptions engine;
    engine.chunk_size = chunk;
    CHECK(same(studies::evaluate_rigid(robot, points, {}, core::EvaluationOptions{}, engine)));
  }
  // The halves a rank split makes (whole tiles), each evaluated on its own, then joined.
  const std::size_t half = points.size() / 2 / engine::kWarmTile * engine::kWarmTile;
  const std::vector<core::Vec3> first(points.begin(), points.begin() + static_cast<std::ptrdiff_t>(half)),
      second(points.begin() + static_cast<std::ptrdiff_t>(half), points.end());
  std::vector<studies::RigidRecord> joined = solve_rigid(robot, first, true);
  const std::vector<studies::RigidRecord> rest = solve_rigid(robot, second, true);
  joined.insert(joined.end(), rest.begin(), rest.end());
  CHECK(same(joined));
}
