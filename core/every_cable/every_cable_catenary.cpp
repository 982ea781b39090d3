#include "core/every_cable/every_cable_catenary.hpp"

#include "core/every_cable/every_cable_straight.hpp"
#include "core/model/tension_limits.hpp"
#include "core/sag/catenary_balance.hpp"
#include "core/three_cable/point_evaluation.hpp"

namespace cdpr::core {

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
                       EveryCableResult* result) {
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

EveryCableResult solve_catenary_every_cable(const Robot& robot, const Frame& frame, const EveryCableProblem& problem,
                                         const Vec3& p_des, const EvaluationOptions& options,
                                         const CommandedLengths* commanded) {
  require_catenary_options(options.model);
  const CatenaryBalance balance = make_catenary_balance(robot, cable_indices(robot), problem.L0, problem.exact_dr);
  EvaluationOptions straight = options;  // the straight models' equilibria are the starts
  straight.model.cable_shape = CableShape::kStraight;
  straight.model.strict = false;
  CatenarySolve best;
  const auto try_from = [&](const Vec3& start) {
    CatenarySolve trial = solve_catenary_balance(balance, start, options.solver.max_iterations);
    if (trial.valid && trial.residual < best.residual) best = std::move(trial);
    return best.residual <= kForceTolerance;
  };
  const bool done =
      try_from(solve_straight_every_cable(robot, frame, problem, p_des, straight, EveryCableMethod::kForceBalance, commanded).p);
  if (!done && commanded == nullptr) {
    for (const Vec3& start : straight_set_starts(robot, p_des, straight)) {
      if (try_from(start)) break;
    }
  }
  if (!best.valid) best = solve_catenary_balance(balance, p_des, options.solver.max_iterations);
  EveryCableResult result;
  result.p_des = p_des;
  classify_catenary(robot, frame, options.model, best, &result);
  return result;
}

}  // namespace cdpr::core
