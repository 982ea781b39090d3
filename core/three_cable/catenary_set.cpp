#include "core/three_cable/catenary_set.hpp"


#include "core/cable/cable_geometry.hpp"
#include "core/model/force_tolerance.hpp"
#include "core/sag/catenary_balance.hpp"
#include "core/three_cable/straight_set.hpp"

namespace cdpr::core {

namespace {

// Whether the platform at p hangs below cable k's sheave centre (the low branch, as
// evaluate_problem); the exact DR's centre is the catenary's, or the straight cable's where slack.
bool below_sheave(const DegmProblem& problem, std::size_t k, const CatenaryPull& pull, const Vec3& p) {
  if (problem.exact_dr) {
    const Vec3 centre = pull.slack ? cable_geometry<double, GeometryOutputs::kLengths>(problem.mounts[k],
                                                                                         problem.pulleys[k], p, true).H
                                   : pull.cable.sheave_centre;
    return p.z() < centre.z();
  }
  const Vec3 p_A = p - problem.mounts[k].A;
  const Vec2T<double> H = pulley_centre<double>(problem.pulleys[k], Vec2T<double>(p_A.head<2>().norm(), p_A.z()));
  return p_A.z() < H.y();
}

SetStatus limits_status(const Robot& robot, const ModelOptions& model, const Vec3& tensions) {
  if (tensions.maxCoeff() > robot.cable.max_tension) return SetStatus::kOverTension;
  if (model.strict && !(tensions.minCoeff() > 0.0)) return SetStatus::kSlack;
  return SetStatus::kConverged;
}

}  // namespace

SetResult evaluate_catenary_set(const Robot& robot, const DegmProblem& problem, const Vec3& p_des, const Vec3& start,
                                const EvaluationOptions& options) {
  require_catenary_options(options.model);
  SetResult result = evaluate_straight_set(robot, problem, p_des, start, options);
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

}  // namespace cdpr::core
