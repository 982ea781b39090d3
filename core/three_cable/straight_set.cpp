#include "core/three_cable/straight_set.hpp"

#include "core/cable/cable_geometry.hpp"
#include "core/three_cable/degm_solver.hpp"

namespace cdpr::core {

SetResult evaluate_straight_set(const Robot& robot, const DegmProblem& problem, const Vec3& p_des,
                              const Vec3& start, const EvaluationOptions& options) {
  SetResult result;
  result.set = problem.set;
  result.p = p_des;
  for (int k = 0; k < 3; ++k) {
    if (geometry_status(problem.mounts[k], problem.pulleys[k], p_des, problem.exact_dr) !=
        GeometryStatus::kValid) {
      result.status = SetStatus::kInaccessible;  // e.g. p_des under a pulley
      return result;
    }
  }
  const DegmSolution solution = solve_degm(problem, start, options.solver);
  result.iterations = solution.iterations;
  result.residual = solution.residual;
  result.p = solution.p;
  result.error = (solution.p - p_des).norm();
  const DegmState<double>& state = solution.state;
  if (state.valid) result.tensions = state.tensions;
  if (!solution.converged) {
    const bool accessible = state.valid && evaluate_degm<double>(problem, p_des).valid;
    result.status = accessible ? SetStatus::kNotConverged : SetStatus::kInaccessible;
    return result;
  }
  // Low branch: the platform hangs below every active sheave centre (in height, as the paper's
    // scheme picks the lower root, whatever the pulleys' axes).
  for (int k = 0; k < 3; ++k) {
    if (!(solution.p.z() < state.cables[k].H.z())) {
      result.status = SetStatus::kInaccessible;
      return result;
    }
  }
  Vec3 checked = result.tensions;
  if (options.model.tension_check == TensionCheck::kDesiredPose) {
    const DegmState<double> at_desired = evaluate_degm<double>(problem, p_des);
    if (!at_desired.valid) {
      result.status = SetStatus::kInaccessible;  // the directions at p_des do not span space
      return result;
    }
    checked = at_desired.tensions;
  }
  result.checked_tensions = checked;
  if (checked.maxCoeff() > robot.cable.max_tension) {
    result.status = SetStatus::kOverTension;
  } else if (options.model.strict && !(checked.minCoeff() > 0.0)) {
    result.status = SetStatus::kSlack;
  } else {
    result.status = SetStatus::kConverged;
  }
  return result;
}

}  // namespace cdpr::core
