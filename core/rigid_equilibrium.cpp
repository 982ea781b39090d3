#include "core/rigid_equilibrium.hpp"

#include <ceres/autodiff_first_order_function.h>
#include <ceres/gradient_problem.h>
#include <ceres/gradient_problem_solver.h>
#include <ceres/tiny_solver.h>
#include <ceres/tiny_solver_autodiff_function.h>

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "core/frame.hpp"
#include "core/residual_levenberg_marquardt.hpp"
#include "core/rigid_catenary.hpp"
#include "core/tension_limits.hpp"

namespace cdpr::core {

namespace {

// The largest orientation error of an equilibrium on the desired pose's branch, rad (29 deg).
constexpr double kBranchAngle = 0.5;

// A step into broken geometry gets this residual on every equation, so the solver rejects it.
constexpr double kInvalidWrenchResidual = 1e7;

void invalid(double* residual, double* jacobian) {
  for (int k = 0; k < 6; ++k) residual[k] = kInvalidWrenchResidual;
  if (jacobian != nullptr) Eigen::Map<Mat6>{jacobian}.setIdentity();
}

// The residual with its analytic Jacobian, at R = R_k exp([w]x): the Jacobian about R (a
// local rotation exp([d]x) after it) times d d / d w, the right Jacobian of exp. Computed
// together (the derivatives reuse each cable's geometry) and kept for the next call.
struct AnalyticWrench {
  using Scalar = double;
  enum { NUM_RESIDUALS = 6, NUM_PARAMETERS = 6 };
  const RigidProblem* problem;
  Mat3 R_k;
  mutable LastEvaluation<6> last;  // a cache: TinySolver calls the function as const

  bool operator()(const double* x, double* residual, double* jacobian) const {
    if (!last.holds(x)) {
      const Vec3 w(x[3], x[4], x[5]);
      last.x = Eigen::Map<const Vec6>(x);
      last.stored = true;
      last.valid = platform_wrench_with_jacobian(*problem, Vec3(x[0], x[1], x[2]), R_k * rotation_exp(w), &last.residual,
                                                 &last.jacobian);
      if (last.valid) last.jacobian.rightCols<3>() = last.jacobian.rightCols<3>() * right_jacobian(w);
    }
    if (!last.valid) {
      invalid(residual, jacobian);
      return false;
    }
    Eigen::Map<Vec6>{residual} = last.residual;
    if (jacobian != nullptr) Eigen::Map<Mat6>{jacobian} = last.jacobian;
    return true;
  }
};

// The same residual for Jets (exact DR, whose lever arm is a fixed point) and differences.
struct WrenchFunctor {
  enum { NUM_RESIDUALS = 6, NUM_PARAMETERS = 6 };
  const RigidProblem* problem;
  Mat3 R_k;

  template <typename T>
  bool operator()(const T* x, T* residual) const {
    Vec6T<T> r;
    if (!platform_wrench<T>(*problem, Vec3T<T>(x[0], x[1], x[2]), R_k, Vec3T<T>(x[3], x[4], x[5]), &r)) {
      for (int k = 0; k < 6; ++k) residual[k] = T(kInvalidWrenchResidual);
      return false;
    }
    for (int k = 0; k < 6; ++k) residual[k] = r[k];
    return true;
  }
};

// Forward differences of the residual, step sqrt(machine epsilon) relative to each unknown
// (how the open-source WireX library differentiates its equilibrium); the residual of the
// last point is kept, as the analytic function keeps its evaluation.
struct ForwardDifferenceWrench {
  using Scalar = double;
  enum { NUM_RESIDUALS = 6, NUM_PARAMETERS = 6 };
  WrenchFunctor wrench;
  mutable LastEvaluation<6> last;  // a cache: TinySolver calls the function as const

  bool operator()(const double* x, double* residual, double* jacobian) const {
    if (!last.holds(x)) {
      last.x = Eigen::Map<const Vec6>(x);
      last.stored = true;
      last.valid = wrench(x, last.residual.data());
    }
    if (!last.valid) {
      invalid(residual, jacobian);
      return false;
    }
    Eigen::Map<Vec6>{residual} = last.residual;
    if (jacobian == nullptr) return true;
    const double step_scale = std::sqrt(std::numeric_limits<double>::epsilon());
    for (int j = 0; j < 6; ++j) {
      double shifted[6];
      std::copy(x, x + 6, shifted);
      const double step = step_scale * std::max(1.0, std::abs(x[j]));
      shifted[j] += step;
      double r[6];
      if (!wrench(shifted, r)) std::fill(r, r + 6, kInvalidWrenchResidual);
      for (int i = 0; i < 6; ++i) jacobian[i + 6 * j] = (r[i] - residual[i]) / step;
    }
    return true;
  }
};

struct RigidSolve {
  Vec3 p = Vec3::Zero();
  Mat3 R = Mat3::Identity();
  Vec6 wrench = Vec6::Zero();
  int iterations = 0;
  bool valid = false;
  double residual() const {
    return valid ? std::max(wrench.head<3>().norm(), wrench.tail<3>().norm()) : std::numeric_limits<double>::infinity();
  }
};

template <typename Function>
int levenberg_marquardt(Function& function, int max_iterations, double tolerance, Vec6* x) {
  // Done once |F|^2 + |M|^2 <= (tolerance / 2)^2: both are then within the tolerance.
  return residual_levenberg_marquardt(function, max_iterations, x, 0.125 * tolerance * tolerance);
}

// One round from (p, R): w starts at 0; the rotation found is folded into R.
int solve_round(const RigidProblem& problem, RigidJacobian method, int max_iterations, Vec3* p, Mat3* R) {
  Vec6 x;
  x << *p, Vec3::Zero();
  int iterations = 0;
  const WrenchFunctor functor{&problem, *R};
  if (method == RigidJacobian::kForwardDifferences) {
    ForwardDifferenceWrench function{functor, {}};
    iterations = levenberg_marquardt(function, max_iterations, problem.wrench_tolerance, &x);
  } else if (method == RigidJacobian::kAnalytic && !problem.exact_dr) {
    AnalyticWrench function{&problem, *R, {}};
    iterations = levenberg_marquardt(function, max_iterations, problem.wrench_tolerance, &x);
  } else {
    ceres::TinySolverAutoDiffFunction<WrenchFunctor, 6, 6> function(functor);  // keeps a reference to functor
    iterations = levenberg_marquardt(function, max_iterations, problem.wrench_tolerance, &x);
  }
  *p = x.head<3>();
  *R = *R * rotation_exp(x.tail<3>());
  return iterations;
}

// Rounds until the residual is below tolerance or stops falling (a rotation folded into R
// makes the next round's Jacobian exact at its start).
RigidSolve solve_from(const RigidProblem& problem, RigidJacobian method, const Vec3& start, const Mat3& R_start,
                 int max_iterations) {
  constexpr int kRounds = 3;
  RigidSolve s;
  s.p = start;
  s.R = R_start;
  double last = std::numeric_limits<double>::infinity();
  for (int round = 0; round < kRounds; ++round) {
    s.iterations += solve_round(problem, method, max_iterations, &s.p, &s.R);
    s.valid = platform_wrench<double>(problem, s.p, s.R, Vec3::Zero(), &s.wrench);
    if (!s.valid || s.residual() <= problem.wrench_tolerance || !(s.residual() < last)) break;
    last = s.residual();
  }
  return s;
}

// Where the solves start: the desired pose, or, when too few cables are taut there for the
// wrench to have a Jacobian of full rank (pulleys can make a cable's path at the desired pose
// shorter than its standard length), straight below it by doubling drops from 0.1 mm; then
// lower by one cable's stretch under the whole weight.
std::vector<Vec3> starts(const RigidProblem& problem, const Vec3& p_des, const Mat3& R_des) {
  const Robot& robot = *problem.robot;
  const int wanted = std::min(robot.rigid_platform() ? 6 : 3, robot.cable_count());
  Vec3 first = p_des;
  double drop = 1e-4;
  for (int k = 0; k < 20 && taut_cables(problem, first, R_des) < wanted; ++k, drop *= 2.0) {
    first = p_des - Vec3(0.0, 0.0, drop);
  }
  double largest = 0.0;
  for (double k : problem.stiffness) largest = std::max(largest, robot.platform_mass * robot.gravity / k);
  return {first, first - Vec3(0.0, 0.0, largest)};
}

// Minus the symmetric part of the wrench's Jacobian at the solution: the Hessian of the
// potential energy where there is one. A point-mass platform has no rotational stiffness.
double smallest_stiffness(const RigidProblem& problem, const RigidSolve& s) {
  Mat6 J;
  Vec6 r;
  if (problem.exact_dr) {
    const WrenchFunctor functor{&problem, s.R};
    ceres::TinySolverAutoDiffFunction<WrenchFunctor, 6, 6> function(functor);
    Vec6 x;
    x << s.p, Vec3::Zero();
    function(x.data(), r.data(), J.data());
  } else {
    platform_wrench_with_jacobian(problem, s.p, s.R, &r, &J);
  }
  return smallest_stiffness_eigenvalue(*problem.robot, J);
}

void measure_cables(const RigidProblem& problem, const RigidSolve& s, RigidResult* result) {
  const Robot& robot = *problem.robot;
  for (int i = 0; i < robot.cable_count(); ++i) {
    const auto k = static_cast<std::size_t>(i);
    const CableGeometry<double> g = cable_geometry<double, GeometryOutputs::kLengths>(
        robot.pulleys[k], robot.winches[k], robot.pulley_of(i), attachment(robot, i, s.p, s.R), problem.exact_dr);
    const double t = problem.stiffness[k] * std::max(0.0, g.L_TE - problem.L0[k]);
    result->tensions.push_back(t);
    if (t <= 0.0) result->slack.push_back(i);
  }
}

void classify(const RigidProblem& problem, const Frame& frame, const ModelOptions& model, const RigidSolve& s,
              RigidResult* result) {
  set_rigid_pose(s.p, s.R, s.wrench, s.valid, s.iterations, result);
  if (s.valid) {
    measure_cables(problem, s, result);
    result->min_stiffness_eigenvalue = smallest_stiffness(problem, s);
  }
  result->status = rigid_status(*problem.robot, frame, model, s.valid, s.residual(), problem.wrench_tolerance, *result);
}

// V for Ceres' line-search minimiser (gradient by Jets), about R_k.
struct RigidEnergyFunctor {
  const RigidProblem* problem;
  Mat3 R_k;

  template <typename T>
  bool operator()(const T* x, T* energy) const {
    return platform_energy<T>(*problem, Vec3T<T>(x[0], x[1], x[2]), R_k, Vec3T<T>(x[3], x[4], x[5]), energy);
  }
};

// When LM stalls where the slack/taut switches make |residual|^2 non-convex (a minimum of it
// that is no equilibrium): the potential energy's minimum by BFGS, which a line search on V
// reaches from anywhere, then LM from there to the tolerance.
RigidSolve solve_by_energy(const RigidProblem& problem, RigidJacobian method, const Vec3& start, const Mat3& R_start,
                      int max_iterations) {
  ceres::GradientProblem energy(
      new ceres::AutoDiffFirstOrderFunction<RigidEnergyFunctor, 6>(new RigidEnergyFunctor{&problem, R_start}));
  ceres::GradientProblemSolver::Options options;
  options.max_num_iterations = 20 * max_iterations;  // a line search needs more steps than LM
  options.function_tolerance = 1e-16;
  options.parameter_tolerance = 1e-16;
  options.gradient_tolerance = 0.1 * problem.wrench_tolerance;
  options.logging_type = ceres::SILENT;
  options.line_search_direction_type = ceres::BFGS;
  ceres::GradientProblemSolver::Summary summary;
  Vec6 x;
  x << start, Vec3::Zero();
  ceres::Solve(options, energy, x.data(), &summary);
  RigidSolve s = solve_from(problem, method, x.head<3>(), R_start * rotation_exp(x.tail<3>()), max_iterations);
  s.iterations += static_cast<int>(summary.iterations.size());
  return s;
}

// When no start converges (stiff cables make the slack/taut switches abrupt): solve with
// softer cables, ten times stiffer each time from the pose before, up to the real ones.
RigidSolve solve_by_continuation(const RigidProblem& problem, RigidJacobian method, const Vec3& p_des, const Mat3& R_des,
                            int max_iterations) {
  constexpr double kSoftStiffness = 1e5;  // N/m: a cable of a few mm and tens of m, at a tenth of steel's E
  const double stiffest = *std::max_element(problem.stiffness.begin(), problem.stiffness.end());
  double scale = std::min(1.0, kSoftStiffness / stiffest);
  RigidSolve s;
  s.p = starts(problem, p_des, R_des).front();
  s.R = R_des;
  for (;; scale = std::min(1.0, 10.0 * scale)) {
    RigidProblem softer = problem;
    for (double& k : softer.stiffness) k *= scale;
    const RigidSolve next = solve_from(softer, method, s.p, s.R, max_iterations);
    if (!next.valid) return next;
    s = next;
    if (scale == 1.0) return s;
  }
}

}  // namespace

void set_rigid_pose(const Vec3& p, const Mat3& R, const Vec6& wrench, bool valid, int iterations, RigidResult* result) {
  result->p = p;
  result->R = R;
  result->error = (p - result->p_des).norm();
  result->orientation_error = orientation_error(result->R_des, R);
  result->force_residual = valid ? wrench.head<3>().norm() : std::numeric_limits<double>::infinity();
  result->moment_residual = valid ? wrench.tail<3>().norm() : std::numeric_limits<double>::infinity();
  result->iterations = iterations;
}

double smallest_stiffness_eigenvalue(const Robot& robot, const Mat6& J) {
  const Mat6 K = -0.5 * (J + J.transpose());
  bool point = robot.center_of_mass.isZero(0.0);
  for (const Vec3& b : robot.anchors) point = point && b.isZero(0.0);
  if (point) return Eigen::SelfAdjointEigenSolver<Mat3>(K.block<3, 3>(0, 0), Eigen::EigenvaluesOnly).eigenvalues()(0);
  return Eigen::SelfAdjointEigenSolver<Mat6>(K, Eigen::EigenvaluesOnly).eigenvalues()(0);
}

SetStatus rigid_status(const Robot& robot, const Frame& frame, const ModelOptions& model, bool valid, double residual,
                       double tolerance, const RigidResult& result) {
  if (!valid) return SetStatus::kInaccessible;
  bool below = true;
  for (const Vec3& a : robot.pulleys) below = below && result.p.z() < a.z();
  if (!below || !frame.contains(result.p)) return SetStatus::kInaccessible;  // above a pulley, or through the floor
  // Another branch: a platform turned over onto a few cables (a fallback can reach one from
  // a pose where the desired branch has no equilibrium).
  if (orientation_error(result.R_des, result.R) > kBranchAngle) return SetStatus::kInaccessible;
  if (!(residual <= tolerance)) return SetStatus::kNotConverged;
  if (const SetStatus limits = tension_limits_status(robot, model, true, result.tensions); limits != SetStatus::kConverged) {
    return limits;
  }
  if (!(result.min_stiffness_eigenvalue > 0.0)) return SetStatus::kUnstable;
  return SetStatus::kConverged;
}

RigidResult solve_rigid_platform(const Robot& robot, const Vec3& p_des, const Mat3& R_des,
                                 const EvaluationOptions& options, RigidJacobian method,
                                 const CommandedLengths* commanded) {
  if (!options.model.elastic) {
    throw std::invalid_argument("the rigid-platform model needs elastic cables: with rigid cables the commanded "
                                "lengths over-determine the pose");
  }
  require_valid_rpy(rpy_from_rotation(R_des), "desired orientation");
  const Frame frame(robot);
  frame.require(p_des);
  RigidProblem problem = make_rigid_problem(robot, p_des, R_des, options.model.exact_dr);
  if (commanded != nullptr) use_commanded_lengths(robot, *commanded, &problem);
  if (options.model.cable_shape == CableShape::kCatenary) {
    if (method != RigidJacobian::kAnalytic) {
      throw std::invalid_argument("--cable-model catenary: the rigid platform's wrench is differentiated by the "
                                  "catenaries' implicit Jacobians (method analytic) only");
    }
    return solve_rigid_catenary(robot, frame, problem, p_des, R_des, options, commanded);
  }
  const Vec3 first = commanded != nullptr ? Vec3(p_des + commanded->start_offset) : p_des;
  RigidResult result;
  result.p_des = p_des;
  result.R_des = R_des;
  RigidSolve best;
  for (const Vec3& start : starts(problem, first, R_des)) {
    const RigidSolve trial = solve_from(problem, method, start, R_des, options.solver.max_iterations);
    if (trial.residual() < best.residual()) best = trial;
    if (best.residual() <= problem.wrench_tolerance) break;
  }
  if (!(best.residual() <= problem.wrench_tolerance)) {
    const RigidSolve ramped = solve_by_continuation(problem, method, first, R_des, options.solver.max_iterations);
    if (ramped.residual() < best.residual()) best = ramped;
  }
  if (!(best.residual() <= problem.wrench_tolerance)) {
    const RigidSolve settled = solve_by_energy(problem, method, starts(problem, first, R_des).front(), R_des,
                                          options.solver.max_iterations);
    if (settled.residual() < best.residual()) best = settled;
  }
  if (!best.valid) best = solve_from(problem, method, first, R_des, options.solver.max_iterations);
  classify(problem, frame, options.model, best, &result);
  return result;
}

}  // namespace cdpr::core
