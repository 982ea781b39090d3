#include "core/three_cable/degm_solver.hpp"

#include <ceres/tiny_solver.h>
#include <ceres/tiny_solver_autodiff_function.h>
#include <fmt/format.h>

#include <cmath>
#include <limits>
#include <optional>
#include <type_traits>
#include <stdexcept>

#include "core/math/residual_levenberg_marquardt.hpp"
#include "core/math/trilateration.hpp"

namespace cdpr::core {

DegmSolution solve_degm(const DegmProblem& problem, const Vec3& start,
                        const SolverOptions& options) {
  switch (options.kind) {
    case SolverKind::kNewton: return solve_degm_newton(problem, start, options);
    case SolverKind::kPaper: return solve_degm_paper(problem, start, options);
  }
  throw std::logic_error("unknown solver kind");
}

namespace {

// TinySolver function with the analytic Jacobian. TinySolver evaluates the residual alone
// at a trial point, then residual and Jacobian at the same point once it accepts the step;
// the Jacobian costs little beside the geometry, so both are computed on the first call and
// the second is served from the cache.
class AnalyticDegmFunction {
 public:
  using Scalar = double;
  enum { NUM_RESIDUALS = 3, NUM_PARAMETERS = 3 };

  explicit AnalyticDegmFunction(const DegmProblem& problem) : problem_(problem) {}

  bool operator()(const double* x, double* residual, double* jacobian) const {
    const Vec3 p(x[0], x[1], x[2]);
    if (!cache_filled_ || p != cached_p_) {
      cached_p_ = p;
      cache_filled_ = true;
      cached_state_ = evaluate_degm<double>(problem_, p);
      if (cached_state_.valid) cached_jacobian_ = degm_jacobian(problem_, p, cached_state_);
    }
    if (!cached_state_.valid) {
      reject_step<3>(residual, jacobian, DegmResidualFunctor::kInvalidResidual);  // m: DEGM_E's unit
      return false;
    }
    Eigen::Map<Vec3> residual_out(residual);
    residual_out = cached_state_.residual;
    if (jacobian) Eigen::Map<Eigen::Matrix3d>{jacobian} = cached_jacobian_;  // column-major
    return true;
  }

  /// The state at p when p was the last point evaluated, else nothing.
  const DegmState<double>* state_at(const Vec3& p) const {
    return cache_filled_ && p == cached_p_ ? &cached_state_ : nullptr;
  }

 private:
  const DegmProblem& problem_;
  mutable bool cache_filled_ = false;
  mutable Vec3 cached_p_;
  mutable Eigen::Matrix3d cached_jacobian_;
  mutable DegmState<double> cached_state_;
};

double residual_norm(const DegmState<double>& state) {
  return state.valid ? state.residual.cwiseAbs().maxCoeff() : std::numeric_limits<double>::infinity();
}

template <typename Function>
DegmSolution run_tiny_solver(const Function& function, const DegmProblem& problem,
                             const Vec3& start, const SolverOptions& options) {
  ceres::TinySolver<Function> solver;
  // Stop on the residual only. function_tolerance is an absolute change of cost and
  // gradient_tolerance a scaled gradient: both could stop far from the root, so they are off.
  constexpr double kTargetResidual = 1e-11;  // m, two orders below residual_tolerance
  solver.options.max_num_iterations = options.max_iterations;
  solver.options.cost_threshold = 0.5 * kTargetResidual * kTargetResidual;
  solver.options.function_tolerance = 0.0;
  solver.options.gradient_tolerance = 0.0;
  solver.options.parameter_tolerance = 1e-16;
  Eigen::Vector3d x = start;
  const auto& summary = solver.Solve(function, &x);
  DegmSolution solution;
  solution.p = x;
  solution.iterations = summary.iterations;
  const DegmState<double>* cached = nullptr;
  if constexpr (std::is_same_v<Function, AnalyticDegmFunction>) cached = function.state_at(x);
  solution.state = cached ? *cached : evaluate_degm<double>(problem, x);
  solution.residual = residual_norm(solution.state);
  solution.converged = solution.residual <= options.residual_tolerance;
  return solution;
}

}  // namespace

DegmSolution solve_degm_newton(const DegmProblem& problem, const Vec3& start,
                               const SolverOptions& options) {
  if (problem.exact_dr) {
    // The exact universal-joint equilibrium is a fixed point inside the geometry: use Jets.
    using AutoDiff = ceres::TinySolverAutoDiffFunction<DegmResidualFunctor, 3, 3>;
    DegmResidualFunctor functor{&problem};
    AutoDiff function(functor);
    return run_tiny_solver(function, problem, start, options);
  }
  AnalyticDegmFunction function(problem);
  return run_tiny_solver(function, problem, start, options);
}

// Paper §2.2.3 and Fig. 6: DGM_E by successive geometric iterations (pulleys placed from the
// current pose, then eq. 9 solved for the pose), nested in successive elastic iterations
// (tensions at the current pose, then the stretched lengths), each until |dp| < eps_P.
DegmSolution solve_degm_paper(const DegmProblem& problem, const Vec3& start,
                              const SolverOptions& options) {
  DegmSolution solution;
  Vec3 p = start;
  Vec3 lengths = problem.unstretched_length;  // the first pass is the rigid DGM_E
  Vec3 p_previous_pass = p;
  auto fail = [&]() {
    solution.p = p;
    solution.state = evaluate_degm<double>(problem, p);
    solution.residual = residual_norm(solution.state);
    solution.converged = false;
    return solution;
  };
  for (int pass = 0;; ++pass) {
    // Geometric loop: DGM_E for the current lengths.
    for (;;) {
      std::array<Vec3, 3> centres;
      Vec3 radii;
      for (int k = 0; k < 3; ++k) {
        const CableGeometry<double> g =
            cable_geometry<double, GeometryOutputs::kLengths>(problem.mounts[k],
                                                              problem.pulleys[k], p, problem.exact_dr);
        if (!g.valid()) return fail();
        centres[k] = g.H;
        const double r = effective_radius(problem.pulleys[k]);
        const double free_length = lengths[k] - g.l_d - g.gamma * r;  // eq. (8)
        radii[k] = std::sqrt(free_length * free_length + r * r);
      }
      const std::optional<Vec3> next = lower_sphere_intersection(centres, radii);
      if (!next) return fail();
      ++solution.iterations;
      const double step = (*next - p).norm();
      p = *next;
      if (step < options.epsilon_p) break;
      if (solution.iterations >= options.max_paper_iterations) return fail();
    }
    const bool settled = pass > 0 && (p - p_previous_pass).norm() < options.epsilon_p;
    if (settled || problem.inextensible()) break;
    p_previous_pass = p;
    // Elastic step: tensions at the current pose stretch the commanded lengths, eq. (13).
    const DegmState<double> state = evaluate_degm<double>(problem, p);
    if (!state.valid) return fail();
    for (int k = 0; k < 3; ++k) {
      lengths[k] = problem.unstretched_length[k] * (1.0 + problem.laws[k].strain(state.tensions[k]));
    }
  }
  solution.p = p;
  solution.state = evaluate_degm<double>(problem, p);
  solution.residual = residual_norm(solution.state);
  // The stop criterion bounds the last step, not the distance to the root: also require the
  // equations to hold to eps_P (in practice the residual is ~1e-8 m).
  solution.converged = solution.residual <= options.epsilon_p;
  return solution;
}

}  // namespace cdpr::core
