#include "app/warm_start_bench.hpp"

#include <fmt/format.h>
#include <fmt/ostream.h>

#include <chrono>
#include <cmath>
#include <nlohmann/json.hpp>

#include "core/robot/frame.hpp"
#include "studies/evaluation/evaluate_points.hpp"
#include "studies/volume/volume_study.hpp"

namespace cdpr::app {

namespace {

struct Run {
  std::vector<studies::PointRecord> records;
  double seconds = 0.0, iterations = 0.0;
};

Run solve(const core::Robot& robot, const core::EvaluationOptions& options, const std::vector<core::Vec3>& points,
          bool warm) {
  engine::EngineOptions engine;
  engine.threads = 1;
  engine.warm_starts = warm;
  const auto start = std::chrono::steady_clock::now();
  Run run;
  run.records = studies::evaluate_points(robot, points, options, engine);
  run.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  for (const studies::PointRecord& r : run.records) run.iterations += r.iterations;
  return run;
}

}  // namespace

WarmStartBench run_warm_start_bench(const core::Robot& robot, const core::EvaluationOptions& options, double spacing) {
  const core::Frame frame(robot);
  const std::vector<core::Vec3> points = studies::cell_grid(frame.box_min(), frame.box_max(), spacing, nullptr).nodes();
  const Run cold = solve(robot, options, points, false), warm = solve(robot, options, points, true);
  WarmStartBench b;
  b.points = points.size();
  const double n = static_cast<double>(points.size());
  b.cold_us = cold.seconds * 1e6 / n, b.warm_us = warm.seconds * 1e6 / n;
  b.cold_iterations = cold.iterations / n, b.warm_iterations = warm.iterations / n;
  for (std::size_t i = 0; i < points.size(); ++i) {
    const studies::PointRecord &c = cold.records[i], &w = warm.records[i];
    b.differ += c.status != w.status || c.set != w.set;
    if (!c.feasible() || !w.feasible()) continue;
    b.largest_gap = std::max(b.largest_gap, (c.p - w.p).norm());
    b.largest_turn = std::max(b.largest_turn, std::abs(c.orientation_error - w.orientation_error));
  }
  return b;
}

void print_warm_start_bench(std::ostream& out, const WarmStartBench& b, double spacing) {
  fmt::print(out,
             "grid lines ({} cells of {:g} m, 1 thread): cold {:.2f} us/point ({:.2f} iterations), warm {:.2f} us/point "
             "({:.2f} iterations) = {:.2f} x faster; {} points differ in status or set, largest pose gap {:.1e} m{}\n",
             b.points, spacing, b.cold_us, b.cold_iterations, b.warm_us, b.warm_iterations, b.cold_us / b.warm_us, b.differ,
             b.largest_gap, b.largest_turn > 0.0 ? fmt::format(", orientation error gap {:.1e} rad", b.largest_turn) : "");
}

nlohmann::json warm_start_bench_json(const WarmStartBench& b) {
  return {{"points", b.points},       {"cold_us", b.cold_us}, {"warm_us", b.warm_us},
          {"cold_iterations", b.cold_iterations}, {"warm_iterations", b.warm_iterations},
          {"differ", b.differ},       {"largest_gap_m", b.largest_gap}, {"largest_orientation_gap_rad", b.largest_turn}};
}

}  // namespace cdpr::app
