#pragma once
// Levenberg-Marquardt (ceres::TinySolver) as the equilibrium solvers run it: stopped only by
// the iteration count, a step below 1e-15 relative, or the cost below a threshold. The
// gradient and cost-change stops are off (they can stop far from the root); the caller judges
// the residual reached.

#include <ceres/tiny_solver.h>

#include <limits>

namespace cdpr::core {

/// Runs from *x (left at the last iterate); cost = ||r||^2 / 2. Returns the iterations.
template <typename Function, typename Vector>
int residual_levenberg_marquardt(Function& function, int max_iterations, Vector* x,
                                 double cost_threshold = std::numeric_limits<double>::epsilon()) {
  ceres::TinySolver<Function> solver;
  solver.options.max_num_iterations = max_iterations;
  solver.options.gradient_tolerance = 0.0;
  solver.options.parameter_tolerance = 1e-15;
  solver.options.function_tolerance = 0.0;
  solver.options.cost_threshold = cost_threshold;
  return solver.Solve(function, x).iterations;
}

}  // namespace cdpr::core
