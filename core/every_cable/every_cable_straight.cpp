#include "core/every_cable/every_cable_straight.hpp"

#include <ceres/autodiff_first_order_function.h>
#include <ceres/gradient_problem.h>
#include <ceres/gradient_problem_solver.h>
#include <ceres/tiny_solver.h>
#include <ceres/tiny_solver_autodiff_function.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>
#include <stdexcept>

#include "core/three_cable/point_evaluation.hpp"
#include "core/math/residual_levenberg_marquardt.hpp"
#include "core/model/tension_limits.hpp"

namespace cdpr::core {

namespace {

// The force balance with its analytic Jacobian (TinySolver function; column-major J).
struct AnalyticForceBalance {
  using Scalar = double;
  enum { NUM_RESIDUALS = 3, NUM_PARAMETERS = 3 };
  const EveryCableProblem* problem;

  bool operator()(const double* x, double* residual, double* jacobian) const {
    Vec3 r;
    Eigen::Matrix3d J;
    if (!force_balance_with_jacobian(*problem, Vec3(x[0], x[1], x[2]), &r, jacobian != nullptr ? &J : nullptr)) {
      reject_step<3>(residual, jacobian);
      return false;
    }
    Eigen::Map<Vec3>{residual} = r;
    if (jacobian != nullptr) Eigen::Map<Eigen::Matrix3d>{jacobian} = J;
    return true;
  }
};

// The same balance, differentiated by Jets (the exact-DR lever arm is a fixed point).
struct JetForceBalance {
  enum { NUM_RESIDUALS = 3, NUM_PARAMETERS = 3 };
  const EveryCableProblem* problem;

  template <typename T>
  bool operator()(const T* x, T* residual) const {
    Vec3T<T> r;
    if (!force_balance<T>(*problem, Vec3T<T>(x[0], x[1], x[2]), &r)) {
      reject_step<3>(residual);
      return false;
    }
    for (int k = 0; k < 3; ++k) residual[k] = r[k];
    return true;
  }
};

// V(p) for Ceres' line-search minimiser (gradient by Jets).
struct EnergyFunctor {
  const EveryCableProblem* problem;

  template <typename T>
  bool operator()(const T* x, T* energy) const {
    return potential_energy<T>(*problem, Vec3T<T>(x[0], x[1], x[2]), energy);
  }
};

// Where the solve starts: p_des, or, when too few cables are taut there for the force
// balance to have a Jacobian of full rank (with pulleys a cable's path at p_des can be
// shorter than the standard length), the first pose straight below p_des with three taut
// cables (or the first with one), dropping by doubling steps from 0.1 mm.
Vec3 starting_pose(const EveryCableProblem& problem, const Vec3& p_des) {
  const int wanted = std::min(3, problem.robot->cable_count());
  if (taut_cables(problem, p_des) >= wanted) return p_des;
  std::optional<Vec3> first_taut;
  double drop = 1e-4;
  for (int k = 0; k < 20 && p_des.z() - drop >= problem.robot->winches.front().z(); ++k, drop *= 2.0) {
    const Vec3 p = p_des - Vec3(0.0, 0.0, drop);
    const int taut = taut_cables(problem, p);
    if (taut >= wanted) return p;
    if (taut > 0 && !first_taut) first_taut = p;
  }
  return first_taut.value_or(p_des);
}

struct Solve {
  Vec3 p;
  double residual = 0.0;
  int iterations = 0;
  bool valid = false;
};

// The pose reached and its force residual, measured the same way whatever the method.
Solve finish(const EveryCableProblem& problem, const Vec3& x, int iterations) {
  Solve out;
  out.p = x;
  out.iterations = iterations;
  Vec3 r;
  out.valid = force_balance<double>(problem, x, &r);
  out.residual = out.valid ? r.norm() : std::numeric_limits<double>::infinity();
  return out;
}

template <typename Function>
Solve levenberg_marquardt(const EveryCableProblem& problem, Function& function, const Vec3& start, int max_iterations) {
  Eigen::Vector3d x = start;
  const int iterations = residual_levenberg_marquardt(function, max_iterations, &x);
  return finish(problem, x, iterations);
}

Solve minimise_energy(const EveryCableProblem& problem, const Vec3& start, int max_iterations) {
  ceres::GradientProblem energy(new ceres::AutoDiffFirstOrderFunction<EnergyFunctor, 3>(new EnergyFunctor{&problem}));
  ceres::GradientProblemSolver::Options options;
  options.max_num_iterations = 20 * max_iterations;  // a line search needs more steps than LM
  options.function_tolerance = 1e-16;
  options.parameter_tolerance = 1e-16;
  options.gradient_tolerance = 0.1 * kForceTolerance;
  options.logging_type = ceres::SILENT;
  options.line_search_direction_type = ceres::BFGS;  // three unknowns: the dense update is cheap
  options.line_search_interpolation_type = ceres::BISECTION;
  ceres::GradientProblemSolver::Summary summary;
  Eigen::Vector3d x = start;
  ceres::Solve(options, energy, x.data(), &summary);
  return finish(problem, x, static_cast<int>(summary.iterations.size()));
}

Solve solve_from(const EveryCableProblem& problem, EveryCableMethod method, const Vec3& start, int max_iterations) {
  if (method == EveryCableMethod::kEnergy) return minimise_energy(problem, start, max_iterations);
  if (method == EveryCableMethod::kForceBalance && !problem.exact_dr) {
    AnalyticForceBalance function{&problem};
    return levenberg_marquardt(problem, function, start, max_iterations);
  }
  const JetForceBalance functor{&problem};  // the adapter keeps a reference to it
  ceres::TinySolverAutoDiffFunction<JetForceBalance, 3, 3> function(functor);
  return levenberg_marquardt(problem, function, start, max_iterations);
}

void classify(const Robot& robot, const Frame& frame, const EveryCableProblem& problem, const Solve& s,
              EveryCableResult* result) {
  result->p = s.p;
  result->error = (s.p - result->p_des).norm();
  result->force_residual = s.residual;
  result->iterations = s.iterations;
  if (!s.valid) {
    result->status = SetStatus::kInaccessible;
    return;
  }
  for (int i = 0; i < robot.cable_count(); ++i) {
    const auto k = static_cast<std::size_t>(i);
    const CableGeometry<double> g =
        cable_geometry<double, GeometryOutputs::kLengths>(problem.mounts[k], robot.pulley_of(static_cast<int>(k)), s.p, problem.exact_dr);
    const double t = problem.laws[k].tension(std::max(0.0, g.L_TE - problem.L0[k]));
    result->tensions.push_back(t);
    if (t <= 0.0) result->slack.push_back(i);
  }
  if (!frame.holds_platform(s.p)) result->status = SetStatus::kInaccessible;
  else if (s.residual > kForceTolerance) result->status = SetStatus::kNotConverged;
  else result->status = tension_limits_status(robot, ModelOptions{}, false, result->tensions);
}

}  // namespace

EveryCableResult solve_straight_every_cable(const Robot& robot, const Frame& frame, const EveryCableProblem& problem,
                                         const Vec3& p_des, const EvaluationOptions& options, EveryCableMethod method,
                                         const CommandedLengths* commanded) {
  const Vec3 first = commanded != nullptr ? Vec3(p_des + commanded->start_offset) : p_des;
  EveryCableResult result;
  result.p_des = p_des;
  // Starts, in order, until one converges: each three-cable set's DEGM_E equilibrium (the
  // all-cable one where the other cables are slack, and close to it elsewhere), then p_des
  // or the first pose below it with three taut cables, then lower by one cable's stretch
  // under the whole weight. The best residual is kept.
  std::vector<Vec3> starts;
  EvaluationOptions sets = options;
  sets.model.cable_shape = CableShape::kStraight;
  sets.model.strict = false;
  sets.model.tension_check = TensionCheck::kSolvedPose;
  for (const SetResult& c : evaluate_point(robot, p_des, sets).candidates) {
    if (c.status == SetStatus::kConverged || c.status == SetStatus::kOverTension) starts.push_back(c.p);
  }
  const Vec3 below = starting_pose(problem, first);
  double largest = 0.0;
  for (const StretchLaw& law : problem.laws) largest = std::max(largest, -problem.w_ext.z() / law.stiffness);
  starts.push_back(below);
  starts.push_back(below - Vec3(0.0, 0.0, largest));
  Solve s;
  s.residual = std::numeric_limits<double>::infinity();
  for (const Vec3& start : starts) {
    const Solve trial = solve_from(problem, method, start, options.solver.max_iterations);
    if (trial.valid && trial.residual < s.residual) s = trial;
    if (s.residual <= kForceTolerance) break;
  }
  if (!std::isfinite(s.residual)) s = solve_from(problem, method, first, options.solver.max_iterations);
  classify(robot, frame, problem, s, &result);
  return result;
}

}  // namespace cdpr::core
