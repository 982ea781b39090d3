#include "core/rigid/rigid_straight.hpp"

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

#include "core/robot/frame.hpp"
#include "core/math/residual_levenberg_marquardt.hpp"
#include "core/rigid/rigid_energy_newton.hpp"
#include "core/model/tension_limits.hpp"

namespace cdpr::core {

namespace {

// The largest orientation error of an equilibrium on the desired pose's branch, rad (29 deg).
constexpr double kBranchAngle = 0.5;

// Where TinySolver stops: |r|^2 / 2 below this, with |F|, |M| then within the tolerance.
double stop_cost(double tolerance) { return 0.125 * tolerance * tolerance; }

// TinySolver (Ceres 2.1) asks for the Jacobian at every step it accepts, and only then checks
// its cost threshold: at the point where it stops, the Jacobian is never read (nor at the
// start, when that is already below the threshold). The functions below leave it out there
// (a step's worth of derivatives per solve), the iterates unchanged; at half the threshold,
// so that round-off cannot make them disagree on the point. TinySolver takes its threshold
// from the function, so that the two cannot differ.
bool jacobian_unread(const Vec6& residual, double stop_cost) { return residual.squaredNorm() < stop_cost; }

// A stop cost below every residual's: for a Jacobian asked outside TinySolver.
constexpr double kEveryJacobianRead = -1.0;

// The residual with its analytic Jacobian, at R = R_k exp([w]x): the Jacobian about R (a
// local rotation exp([d]x) after it) times d d / d w, the right Jacobian of exp. The
// residual's pass keeps each cable's geometry, which the derivatives reuse if a Jacobian is
// asked for at that point (not at a rejected trial step, nor where the solver stops).
struct AnalyticWrench {
  using Scalar = double;
  enum { NUM_RESIDUALS = 6, NUM_PARAMETERS = 6 };
  const RigidProblem* problem;
  Mat3 R_k;
  double stop_cost;
  // Caches: TinySolver calls the function as const.
  mutable LastEvaluation<6> last;
  mutable bool differentiated = false;
  mutable std::vector<CableGeometry<double>> cables;

  bool operator()(const double* x, double* residual, double* jacobian) const {
    const Vec3 p(x[0], x[1], x[2]), w(x[3], x[4], x[5]);
    if (!last.holds(x)) {
      last.x = Eigen::Map<const Vec6>(x);
      last.stored = true;
      last.valid = platform_wrench_keeping_cables(*problem, p, R_k * rotation_exp(w), &last.residual, &cables);
      differentiated = false;
    }
    if (!last.valid) {
      reject_step<6>(residual, jacobian);
      return false;
    }
    Eigen::Map<Vec6>{residual} = last.residual;
    if (jacobian == nullptr) return true;
    if (!differentiated && !jacobian_unread(last.residual, stop_cost)) {
      last.jacobian = platform_wrench_jacobian(*problem, p, R_k * rotation_exp(w), cables);
      last.jacobian.rightCols<3>() = last.jacobian.rightCols<3>() * right_jacobian(w);
      differentiated = true;
    }
    if (differentiated) {
      Eigen::Map<Mat6>{jacobian} = last.jacobian;
    } else {
      Eigen::Map<Mat6>{jacobian}.setIdentity();
    }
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
      reject_step<6>(residual);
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
  double stop_cost;
  mutable LastEvaluation<6> last;  // a cache: TinySolver calls the function as const

  bool operator()(const double* x, double* residual, double* jacobian) const {
    if (!last.holds(x)) {
      last.x = Eigen::Map<const Vec6>(x);
      last.stored = true;
      last.valid = wrench(x, last.residual.data());
    }
    if (!last.valid) {
      reject_step<6>(residual, jacobian);
      return false;
    }
    Eigen::Map<Vec6>{residual} = last.residual;
    if (jacobian == nullptr) return true;
    if (jacobian_unread(last.residual, stop_cost)) {
      Eigen::Map<Mat6>{jacobian}.setIdentity();
      return true;
    }
    const double step_scale = std::sqrt(std::numeric_limits<double>::epsilon());
    for (int j = 0; j < 6; ++j) {
      double shifted[6];
      std::copy(x, x + 6, shifted);
      const double step = step_scale * std::max(1.0, std::abs(x[j]));
      shifted[j] += step;
      double r[6];
      if (!wrench(shifted, r)) reject_step<6>(r);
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
  std::vector<CableGeometry<double>> cables;  ///< each cable at (p, R), where the solve kept them
  double stiffness = std::numeric_limits<double>::quiet_NaN();  ///< smallest eigenvalue, once computed
  double residual() const {
    return valid ? std::max(wrench.head<3>().norm(), wrench.tail<3>().norm()) : std::numeric_limits<double>::infinity();
  }
};

// One round from (p, R): w starts at 0; the rotation found is folded into R.
int solve_round(const RigidProblem& problem, RigidJacobian method, int max_iterations, Vec3* p, Mat3* R) {
  Vec6 x;
  x << *p, Vec3::Zero();
  int iterations = 0;
  const WrenchFunctor functor{&problem, *R};
  // Done once |F|^2 + |M|^2 <= (tolerance / 2)^2: both are then within the tolerance.
  const double stop = stop_cost(problem.wrench_tolerance);
  if (method == RigidJacobian::kForwardDifferences) {
    ForwardDifferenceWrench function{functor, stop, {}};
    iterations = residual_levenberg_marquardt(function, max_iterations, &x, function.stop_cost);
  } else if (method == RigidJacobian::kAnalytic && !problem.exact_dr) {
    AnalyticWrench function{&problem, *R, stop, {}, false, {}};
    iterations = residual_levenberg_marquardt(function, max_iterations, &x, function.stop_cost);
  } else {
    ceres::TinySolverAutoDiffFunction<WrenchFunctor, 6, 6> function(functor);  // keeps a reference to functor
    iterations = residual_levenberg_marquardt(function, max_iterations, &x, stop);
  }
  *p = x.head<3>();
  *R = *R * rotation_exp(x.tail<3>());
  return iterations;
}

// Rounds until the residual is below tolerance or stalls (a rotation folded into R makes the
// next round's Jacobian exact at its start). A round that does not halve the residual is
// the last: where LM creeps along a slack/taut switch, the fallbacks are cheaper.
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
    if (!s.valid || s.residual() <= problem.wrench_tolerance || !(s.residual() < 0.5 * last)) break;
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
  for (const StretchLaw& law : problem.laws) largest = std::max(largest, robot.platform_mass * robot.gravity / law.stiffness);
  return {first, first - Vec3(0.0, 0.0, largest)};
}

// Minus the symmetric part of the wrench's Jacobian at the solution: the Hessian of the
// potential energy where there is one. A point-mass platform has no rotational stiffness.
double smallest_stiffness(const RigidProblem& problem, const RigidSolve& s) {
  if (!std::isnan(s.stiffness)) return s.stiffness;
  if (!s.cables.empty()) return smallest_stiffness_eigenvalue(*problem.robot, platform_wrench_jacobian(problem, s.p, s.R, s.cables));
  EnergyIterate at;
  evaluate_energy_iterate(problem, s.p, s.R, &at);  // the exact DR keeps no cables: Jets then
  return smallest_stiffness_eigenvalue(*problem.robot, rigid_wrench_jacobian(problem, RigidJacobian::kAnalytic, at));
}

void measure_cables(const RigidProblem& problem, const RigidSolve& s, RigidResult* result) {
  const Robot& robot = *problem.robot;
  for (int i = 0; i < robot.cable_count(); ++i) {
    const auto k = static_cast<std::size_t>(i);
    const CableGeometry<double> g =
        !s.cables.empty() ? s.cables[k]
                          : cable_geometry<double, GeometryOutputs::kLengths>(problem.mounts[k],
                                                                             robot.pulley_of(i),
                                                                             attachment(robot, i, s.p, s.R), problem.exact_dr);
    const double t = problem.laws[k].tension(std::max(0.0, g.L_TE - problem.L0[k]));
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

// V for Ceres' line search, its gradient from the residual (platform_energy_gradient): two
// passes over the cables, against a six-component Jet's one.
class AnalyticEnergy final : public ceres::FirstOrderFunction {
 public:
  AnalyticEnergy(const RigidProblem* problem, const Mat3& R_k) : problem_(problem), R_k_(R_k) {}
  int NumParameters() const override { return 6; }
  bool Evaluate(const double* x, double* energy, double* gradient) const override {
    const Vec3 p(x[0], x[1], x[2]), w(x[3], x[4], x[5]);
    if (gradient == nullptr) return platform_energy<double>(*problem_, p, R_k_, w, energy);
    Vec6 g;
    if (!platform_energy_gradient(*problem_, p, R_k_, w, energy, &g)) return false;
    Eigen::Map<Vec6>{gradient} = g;
    return true;
  }

 private:
  const RigidProblem* problem_;
  Mat3 R_k_;
};

// The bisector DR's residual is not V's gradient (they differ by ~1e-7 m): Jets there.
ceres::FirstOrderFunction* energy_function(const RigidProblem& problem, const Mat3& R_k) {
  if (residual_is_energy_gradient(problem)) return new AnalyticEnergy(&problem, R_k);
  return new ceres::AutoDiffFirstOrderFunction<RigidEnergyFunctor, 6>(new RigidEnergyFunctor{&problem, R_k});
}

// When Newton and LM stall where the slack/taut switches make |residual|^2 non-convex (a
// minimum of it that is no equilibrium): the potential energy's minimum by BFGS, which a line
// search on V reaches from anywhere, then LM from there to the tolerance.
RigidSolve solve_by_energy(const RigidProblem& problem, RigidJacobian method, const Vec3& start, const Mat3& R_start,
                      int max_iterations) {
  ceres::GradientProblem energy(energy_function(problem, R_start));
  ceres::GradientProblemSolver::Options options;
  options.max_num_iterations = 20 * max_iterations;  // a line search needs more steps than LM
  options.function_tolerance = 1e-16;
  options.parameter_tolerance = 1e-16;
  options.gradient_tolerance = 0.1 * problem.wrench_tolerance;
  options.logging_type = ceres::SILENT;
  options.line_search_direction_type = ceres::BFGS;
  // The first inverse Hessian is the identity times the curvature seen along the first step
  // (one scalar): the identity alone is off by the cables' stiffness (about 1e5 N/m), and
  // from it BFGS took about three times the iterations (and settled more often on a platform
  // turned over).
  options.use_approximate_eigenvalue_bfgs_scaling = true;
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
  const double stiffest = stiffest_cable(problem.laws);
  double scale = std::min(1.0, kSoftStiffness / stiffest);
  RigidSolve s;
  s.p = starts(problem, p_des, R_des).front();
  s.R = R_des;
  for (;; scale = std::min(1.0, 10.0 * scale)) {
    RigidProblem softer = problem;
    for (StretchLaw& law : softer.laws) law = law.scaled(scale);
    const RigidSolve next = solve_from(softer, method, s.p, s.R, max_iterations);
    if (!next.valid) return next;
    s = next;
    if (scale == 1.0) return s;
  }
}

bool converged(const RigidProblem& problem, const RigidSolve& s) { return s.residual() <= problem.wrench_tolerance; }

WrenchJacobian jacobian_by(const RigidProblem& problem, RigidJacobian method) {
  return [&problem, method](const EnergyIterate& at) { return rigid_wrench_jacobian(problem, method, at); };
}

// Newton on the potential energy (core/rigid/rigid_energy_newton.hpp), which the slack/taut
// switches do not slow down as they do LM on |r|^2.
RigidSolve solve_by_newton(const RigidProblem& problem, RigidJacobian method, const Vec3& start, const Mat3& R_start,
                      int max_iterations) {
  EnergyNewtonResult n = newton_on_energy(problem, start, R_start, max_iterations, stop_cost(problem.wrench_tolerance),
                                          jacobian_by(problem, method));
  RigidSolve s;
  s.p = n.at.p;
  s.R = n.at.R;
  s.wrench = n.at.residual;
  s.valid = n.at.valid;
  s.iterations = n.iterations;
  s.cables = std::move(n.at.cables);
  return s;
}

// Converged on the desired branch, below the pulleys and in the frame.
bool settled_within_reach(const RigidProblem& problem, const Frame& frame, const Mat3& R_des, const RigidSolve& s) {
  return converged(problem, s) && orientation_error(R_des, s.R) <= kBranchAngle && frame.holds_platform(s.p);
}

// Where Newton on the energy stops short, or on a point that will not do: LM from the first
// start, BFGS down the energy, LM from the second start, the continuation. A minimum of the
// energy can be another branch (a platform turned over onto a few cables, where the path
// down the energy leaves the desired one), or out of reach: BFGS's, then Newton's, are kept
// then only if every other fallback fails too (the least residual wins, whatever its status).
RigidSolve solve_by_fallbacks(const RigidProblem& problem, const Frame& frame, RigidJacobian method, const Vec3& first,
                              const Mat3& R_des, int max_iterations, const RigidSolve& newton) {
  const std::vector<Vec3> from = starts(problem, first, R_des);
  RigidSolve best = solve_from(problem, method, from.front(), R_des, max_iterations);
  if (converged(problem, best)) return best;
  const RigidSolve settled = solve_by_energy(problem, method, from.front(), R_des, max_iterations);
  if (settled_within_reach(problem, frame, R_des, settled)) return settled;
  const auto keep = [&](const RigidSolve& trial) {
    if (trial.residual() < best.residual()) best = trial;
    return converged(problem, best);
  };
  if (keep(solve_from(problem, method, from.back(), R_des, max_iterations))) return best;
  if (keep(solve_by_continuation(problem, method, first, R_des, max_iterations))) return best;
  keep(settled);
  keep(newton);
  if (!best.valid) best = solve_from(problem, method, first, R_des, max_iterations);
  return best;
}

// Newton on the energy from the first start; kept where it settles within reach on a stable
// equilibrium (its steps go down V, but can end on a saddle's side of a slack/taut switch),
// else the fallbacks, their iterations counted after Newton's.
RigidSolve solve_equilibrium(const RigidProblem& problem, const Frame& frame, RigidJacobian method, const Vec3& first,
                             const Mat3& R_des, int max_iterations) {
  RigidSolve newton = solve_by_newton(problem, method, starts(problem, first, R_des).front(), R_des, max_iterations);
  if (settled_within_reach(problem, frame, R_des, newton)) {
    newton.stiffness = smallest_stiffness(problem, newton);
    if (newton.stiffness > 0.0) return newton;
  }
  RigidSolve unsettled = newton;
  unsettled.iterations = 0;  // counted once, below, whichever solve is kept
  RigidSolve s = solve_by_fallbacks(problem, frame, method, first, R_des, max_iterations, unsettled);
  s.iterations += newton.iterations;
  return s;
}

// Two equilibria of one command differ in which cables are slack (the platform swung onto
// other cables), and they meet where a taut cable's tension passes through zero: a warm
// answer with a taut cable below kWarmTautShare of the weight may be the other one.
bool clear_of_slack_switches(const Robot& robot, const RigidResult& r) {
  const double least = kWarmTautShare * robot.platform_mass * robot.gravity;
  return std::none_of(r.tensions.begin(), r.tensions.end(), [&](double t) { return t > 0.0 && t < least; });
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

Mat6 rigid_wrench_jacobian(const RigidProblem& problem, RigidJacobian method, const EnergyIterate& at) {
  Vec6 x, r;
  x << at.p, Vec3::Zero();
  Mat6 J;
  const WrenchFunctor functor{&problem, at.R};
  if (method == RigidJacobian::kForwardDifferences) {
    ForwardDifferenceWrench function{functor, kEveryJacobianRead, {}};
    function.last.store(x, at.residual);
    function(x.data(), r.data(), J.data());
  } else if (method == RigidJacobian::kAnalytic && !at.cables.empty()) {
    J = platform_wrench_jacobian(problem, at.p, at.R, at.cables);
  } else {
    ceres::TinySolverAutoDiffFunction<WrenchFunctor, 6, 6> function(functor);
    function(x.data(), r.data(), J.data());
  }
  return J;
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
  if (!frame.holds_platform(result.p)) return SetStatus::kInaccessible;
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

RigidResult solve_straight_rigid(const Frame& frame, const RigidProblem& problem, const Vec3& p_des,
                                 const Mat3& R_des, const EvaluationOptions& options, RigidJacobian method,
                                 const CommandedLengths* commanded, const RigidStart* warm) {
  const auto result_of = [&](const RigidSolve& s) {
    RigidResult result;
    result.p_des = p_des;
    result.R_des = R_des;
    classify(problem, frame, options.model, s, &result);
    return result;
  };
  const int max_iterations = options.solver.max_iterations;
  if (warm != nullptr) {
    const RigidSolve newton = solve_by_newton(problem, method, warm->p, warm->R, max_iterations);
    if (settled_within_reach(problem, frame, R_des, newton)) {
      RigidResult result = result_of(newton);
      if (result.feasible() && (result.p - warm->p).norm() <= warm->reach &&
          orientation_error(warm->R, result.R) <= kWarmTurn && clear_of_slack_switches(*problem.robot, result)) {
        return result;
      }
    }
  }
  const Vec3 first = commanded != nullptr ? Vec3(p_des + commanded->start_offset) : p_des;
  return result_of(solve_equilibrium(problem, frame, method, first, R_des, max_iterations));
}

}  // namespace cdpr::core
