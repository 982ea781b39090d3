#pragma once
// Levenberg-Marquardt (ceres::TinySolver) as the equilibrium solvers run it: stopped only by
// the iteration count, a step below 1e-15 relative, or the cost below a threshold. The
// gradient and cost-change stops are off (they can stop far from the root); the caller judges
// the residual reached.

#include <ceres/tiny_solver.h>

#include <Eigen/Core>

#include <limits>

namespace cdpr::core {

/// The last point a TinySolver function evaluated: TinySolver evaluates the residual of a trial
/// step, then, once it accepts the step, the residual and Jacobian at that same point (an
/// evaluation of every cable, kept rather than repeated).
template <int N>
struct LastEvaluation {
  bool stored = false, valid = false;
  Eigen::Matrix<double, N, 1> x, residual;
  Eigen::Matrix<double, N, N> jacobian;
  bool holds(const double* at) const { return stored && Eigen::Map<const Eigen::Matrix<double, N, 1>>(at) == x; }
  /// A valid evaluation made elsewhere, kept as this function's own.
  void store(const Eigen::Matrix<double, N, 1>& at, const Eigen::Matrix<double, N, 1>& r) {
    x = at;
    residual = r;
    stored = valid = true;
  }
};

/// The residual a step into broken geometry (or a catenary that does not reach) gets on every
/// equation of a force balance or wrench (N, N m), so that the solver rejects the step.
inline constexpr double kRejectedResidual = 1e7;

/// Fills a rejected step's residual with `value` (and its Jacobian, when asked, with the
/// identity): what every TinySolver function of the equilibrium solvers returns there.
template <int N, typename T>
void reject_step(T* residual, double* jacobian = nullptr, double value = kRejectedResidual) {
  for (int k = 0; k < N; ++k) residual[k] = T(value);
  if (jacobian != nullptr) Eigen::Map<Eigen::Matrix<double, N, N>>{jacobian}.setIdentity();
}

/// TinySolver's default trust region: damping 1e-4 of J^T J's diagonal at the first step.
inline constexpr double kDefaultTrustRegion = 1e4;

/// Runs from *x (left at the last iterate); cost = ||r||^2 / 2. Returns the iterations.
/// A larger `trust_region` damps the first steps less (each step's reduction of the residual
/// is at best about the damping): for starts already near the root.
template <typename Function, typename Vector>
int residual_levenberg_marquardt(Function& function, int max_iterations, Vector* x,
                                 double cost_threshold = std::numeric_limits<double>::epsilon(),
                                 double trust_region = kDefaultTrustRegion) {
  ceres::TinySolver<Function> solver;
  solver.options.initial_trust_region_radius = trust_region;
  solver.options.max_num_iterations = max_iterations;
  solver.options.gradient_tolerance = 0.0;
  solver.options.parameter_tolerance = 1e-15;
  solver.options.function_tolerance = 0.0;
  solver.options.cost_threshold = cost_threshold;
  return solver.Solve(function, x).iterations;
}

}  // namespace cdpr::core
