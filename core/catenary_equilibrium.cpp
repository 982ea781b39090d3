#include "core/catenary_equilibrium.hpp"

#include <limits>
#include <stdexcept>

#include "core/cable_geometry.hpp"
#include "core/residual_levenberg_marquardt.hpp"
#include "core/tension_limits.hpp"

namespace cdpr::core {

namespace {

// The balance with its Jacobian (TinySolver function; column-major J), the last evaluation
// kept (each is a catenary per cable), with its cables' pulls.
struct CatenaryFunction {
  using Scalar = double;
  enum { NUM_RESIDUALS = 3, NUM_PARAMETERS = 3 };
  const CatenaryBalance* balance;
  mutable LastEvaluation<3> last;  // a cache: TinySolver calls the function as const
  mutable std::vector<CatenaryPull> pulls;

  bool evaluate(const double* x) const {
    if (!last.holds(x)) {
      last.x = Eigen::Map<const Vec3>(x);
      last.stored = true;
      last.valid = catenary_force_balance(*balance, last.x, &last.residual, &last.jacobian, &pulls);
    }
    return last.valid;
  }
  bool operator()(const double* x, double* residual, double* jacobian) const {
    if (!evaluate(x)) {
      reject_step<3>(residual, jacobian);
      return false;
    }
    Eigen::Map<Vec3>{residual} = last.residual;
    if (jacobian != nullptr) Eigen::Map<Mat3>{jacobian} = last.jacobian;
    return true;
  }
};

// Whether the platform at p hangs below cable k's sheave centre (the low branch, as
// evaluate_problem); the exact DR's centre is the catenary's, or the straight cable's where slack.
bool below_sheave(const DegmProblem& problem, std::size_t k, const CatenaryPull& pull, const Vec3& p) {
  if (problem.exact_dr) {
    const Vec3 centre = pull.slack ? cable_geometry<double, GeometryOutputs::kLengths>(problem.A[k], problem.C[k],
                                                                                         problem.pulleys[k], p, true).H
                                   : pull.cable.sheave_centre;
    return p.z() < centre.z();
  }
  const Vec3 p_A = p - problem.A[k];
  const Vec2T<double> H = pulley_centre<double>(problem.pulleys[k], Vec2T<double>(p_A.head<2>().norm(), p_A.z()));
  return p_A.z() < H.y();
}

SetStatus limits_status(const Robot& robot, const ModelOptions& model, const Vec3& tensions) {
  if (tensions.maxCoeff() > robot.cable.max_tension) return SetStatus::kOverTension;
  if (model.strict && !(tensions.minCoeff() > 0.0)) return SetStatus::kSlack;
  return SetStatus::kConverged;
}

}  // namespace

CatenarySolve solve_catenary_balance(const CatenaryBalance& balance, const Vec3& start, int max_iterations) {
  CatenaryFunction function{&balance, {}, {}};
  Eigen::Vector3d x = start;
  CatenarySolve out;
  // The starts are mostly the straight model's equilibria, within Newton's basin: damping 1e-6
  // rather than 1e-4 saves a step (a catenary per cable) on most poses; from a start farther
  // away (the desired pose, a last resort) LM raises the damping as steps fail.
  out.iterations = residual_levenberg_marquardt(function, max_iterations, &x, std::numeric_limits<double>::epsilon(), 1e6);
  out.p = x;
  out.valid = function.evaluate(x.data());  // usually the last point evaluated
  if (out.valid) out.residual = function.last.residual.norm();
  out.pulls = std::move(function.pulls);
  return out;
}

SetResult evaluate_catenary_set(const Robot& robot, const DegmProblem& problem, const Vec3& p_des, const Vec3& start,
                                const EvaluationOptions& options) {
  require_catenary_options(options.model);
  EvaluationOptions straight = options;
  straight.model.cable_shape = CableShape::kStraight;
  SetResult result = evaluate_problem(robot, problem, p_des, start, straight);
  if (result.status == SetStatus::kInaccessible && result.iterations == 0) return result;  // no geometry at p_des
  const CatenaryBalance balance = make_catenary_balance(robot, {problem.set.begin(), problem.set.end()},
                                                        {problem.unstretched_length.begin(), problem.unstretched_length.end()},
                                                        problem.exact_dr);
  const bool straight_solved = result.status != SetStatus::kNotConverged && result.status != SetStatus::kInaccessible;
  const CatenarySolve s = solve_catenary_balance(balance, straight_solved ? result.p : start, options.solver.max_iterations);
  result.iterations = s.iterations;
  result.residual = s.residual;
  result.p = s.p;
  result.error = (s.p - p_des).norm();
  result.tensions.setZero();
  if (!s.valid) {
    result.status = SetStatus::kInaccessible;
    return result;
  }
  for (int k = 0; k < 3; ++k) result.tensions[k] = largest_tension(s.pulls[static_cast<std::size_t>(k)]);
  result.checked_tensions = result.tensions;
  bool below = true;  // the low branch: below every active sheave centre, as evaluate_problem
  for (std::size_t k = 0; k < 3; ++k) below = below && below_sheave(problem, k, s.pulls[k], s.p);
  if (!below) result.status = SetStatus::kInaccessible;
  else if (!(s.residual <= kForceTolerance)) result.status = SetStatus::kNotConverged;
  else result.status = limits_status(robot, options.model, result.tensions);
  return result;
}

void require_catenary_options(const ModelOptions& model) {
  if (model.tension_check == TensionCheck::kDesiredPose) {
    throw std::invalid_argument("--tension-at desired: the catenary model checks the tensions where the platform "
                                "rests (--tension-at solved)");
  }
  if (!model.elastic) throw std::invalid_argument("--cable-model catenary needs elastic cables (not --rigid)");
}

namespace {

// The straight model's equilibria for the same lengths: every cable's, then (only when the
// catenary does not converge from that one) each set's.
std::vector<Vec3> straight_set_starts(const Robot& robot, const Vec3& p_des, const EvaluationOptions& straight) {
  std::vector<Vec3> starts;
  for (const SetResult& c : evaluate_point(robot, p_des, straight).candidates) {
    if (c.status == SetStatus::kConverged || c.status == SetStatus::kOverTension) starts.push_back(c.p);
  }
  return starts;
}

void classify_catenary(const Robot& robot, const Frame& frame, const ModelOptions& model, const CatenarySolve& s,
                       AllCableResult* result) {
  result->p = s.p;
  result->error = (s.p - result->p_des).norm();
  result->force_residual = s.residual;
  result->iterations = s.iterations;
  if (!s.valid) {
    result->status = SetStatus::kInaccessible;
    return;
  }
  for (std::size_t i = 0; i < s.pulls.size(); ++i) {
    result->tensions.push_back(largest_tension(s.pulls[i]));
    if (s.pulls[i].slack) result->slack.push_back(static_cast<int>(i));
  }
  if (!frame.holds_platform(s.p)) result->status = SetStatus::kInaccessible;
  else if (!(s.residual <= kForceTolerance)) result->status = SetStatus::kNotConverged;
  else result->status = tension_limits_status(robot, model, false, result->tensions);
}

}  // namespace

AllCableResult solve_all_cables_catenary(const Robot& robot, const Frame& frame, const AllCableProblem& problem,
                                         const Vec3& p_des, const EvaluationOptions& options,
                                         const CommandedLengths* commanded) {
  require_catenary_options(options.model);
  const CatenaryBalance balance = make_catenary_balance(robot, all_cables(robot), problem.L0, problem.exact_dr);
  EvaluationOptions straight = options;
  straight.model.cable_shape = CableShape::kStraight;
  straight.model.strict = false;
  CatenarySolve best;
  const auto try_from = [&](const Vec3& start) {
    CatenarySolve trial = solve_catenary_balance(balance, start, options.solver.max_iterations);
    if (trial.valid && trial.residual < best.residual) best = std::move(trial);
    return best.residual <= kForceTolerance;
  };
  const bool done = try_from(solve_all_cables(robot, p_des, straight, AllCableMethod::kForceBalance, commanded).p);
  if (!done && commanded == nullptr) {
    for (const Vec3& start : straight_set_starts(robot, p_des, straight)) {
      if (try_from(start)) break;
    }
  }
  if (!best.valid) best = solve_catenary_balance(balance, p_des, options.solver.max_iterations);
  AllCableResult result;
  result.p_des = p_des;
  classify_catenary(robot, frame, options.model, best, &result);
  return result;
}

}  // namespace cdpr::core
