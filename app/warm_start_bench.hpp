#pragma once
// `cdpr bench solver`'s warm starts: the frame's cells along their grid lines solved cold (each
// from p_des) and warm (each from its neighbour), one thread, in one run: time and iterations
// per point, and whether any status, set or pose differs.

#include <nlohmann/json_fwd.hpp>
#include <ostream>

#include "core/model/evaluation_options.hpp"
#include "core/robot/robot.hpp"

namespace cdpr::app {

struct WarmStartBench {
  std::size_t points = 0;
  double cold_us = 0.0, warm_us = 0.0;                  ///< per point
  double cold_iterations = 0.0, warm_iterations = 0.0;  ///< per point, every candidate set's
  std::size_t differ = 0;                               ///< points whose status or set differs
  double largest_gap = 0.0;                             ///< m, between feasible poses
  /// rad, between feasible poses' orientation errors (a rigid platform; 0 for a point mass)
  double largest_turn = 0.0;
};

/// The cells of `spacing` over the robot's frame, cold and warm.
WarmStartBench run_warm_start_bench(const core::Robot& robot, const core::EvaluationOptions& options, double spacing);

void print_warm_start_bench(std::ostream& out, const WarmStartBench& b, double spacing);
nlohmann::json warm_start_bench_json(const WarmStartBench& b);

}  // namespace cdpr::app
