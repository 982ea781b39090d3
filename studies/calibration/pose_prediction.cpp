#include "studies/calibration/pose_prediction.hpp"

#include "core/equilibrium/equilibrium_model.hpp"
#include "studies/compensation/command_execution.hpp"

namespace cdpr::studies {

namespace {

// The solvers' equilibrium of the equations (every candidate set's start and fallbacks).
std::optional<core::PlatformPose> full_solve(const core::Robot& robot, const core::EquilibriumEquations& e,
                                             const core::EvaluationOptions& options, core::SetStatus* status) {
  const bool three = e.kind == core::EquilibriumKind::kThreeCables;
  const ExecutedCommand r = execute_command(robot, e.p_des, LengthCommand{e.commanded, three, e.set, {}}, options);
  *status = r.status;
  // The limits of feasibility do not apply: the tracker measured where the robot is.
  const bool solved = r.status == core::SetStatus::kConverged || r.status == core::SetStatus::kOverTension ||
                      r.status == core::SetStatus::kSlack;
  if (!solved) return std::nullopt;
  return core::PlatformPose{r.p, r.R};
}

// The candidate's equilibrium on `robot`: Newton from its last pose, else the full solver.
bool solve_candidate(const core::Robot& robot, const core::EvaluationOptions& options, const core::EquilibriumEquations& e,
                     core::PlatformPose* pose) {
  core::PlatformPose next = *pose;
  if (!core::newton_equilibrium(robot, options, e, &next)) {
    core::SetStatus status = core::SetStatus::kNotConverged;
    const std::optional<core::PlatformPose> solved = full_solve(robot, e, options, &status);
    if (!solved) return false;
    next = *solved;
    if (!core::newton_equilibrium(robot, options, e, &next)) return false;
  }
  *pose = next;
  return true;
}

// Every set the three-cable model solves at p_des with the commanded lengths.
std::vector<core::CableSet> solved_sets(const core::EquilibriumModel& model, const Measurement& m, core::SetStatus* status) {
  const core::Equilibrium r = model.solve(core::Command(m.p_des, m.commanded));
  std::vector<core::CableSet> sets;
  *status = core::SetStatus::kInaccessible;
  for (const core::SetResult& c : r.candidates) {
    *status = c.status;
    if (c.status == core::SetStatus::kConverged || c.status == core::SetStatus::kOverTension) sets.push_back(c.set);
  }
  return sets;
}

}  // namespace

std::optional<PosePrediction> predict_pose(const core::Robot& robot, const Measurement& m,
                                           const core::EvaluationOptions& options, core::SetStatus* status) {
  const core::EquilibriumModel model(robot, options);
  const core::EquilibriumEquations base{model.kind(), {}, m.commanded, m.p_des, model.desired_rotation()};
  PosePrediction out;
  if (base.kind == core::EquilibriumKind::kThreeCables) {
    for (const core::CableSet& set : solved_sets(model, m, status)) {
      out.candidates.push_back(base);
      out.candidates.back().set = set;
    }
  } else {
    out.candidates.push_back(base);
  }
  for (const core::EquilibriumEquations& e : out.candidates) {
    const std::optional<core::PlatformPose> pose = full_solve(robot, e, options, status);
    out.poses.push_back(pose.value_or(core::PlatformPose{m.p_des, base.R_des}));
  }
  out.solved.assign(out.candidates.size(), false);
  if (!update_pose(robot, options, m.measured, &out)) return std::nullopt;
  *status = core::SetStatus::kConverged;
  return out;
}

bool update_pose(const core::Robot& robot, const core::EvaluationOptions& options, const core::Vec3& measured,
                 PosePrediction* prediction) {
  bool any = false;
  for (std::size_t k = 0; k < prediction->candidates.size(); ++k) {
    prediction->solved[k] = solve_candidate(robot, options, prediction->candidates[k], &prediction->poses[k]);
    const bool nearer = !any || (prediction->poses[k].p - measured).norm() < (prediction->pose().p - measured).norm();
    if (prediction->solved[k] && nearer) {
      prediction->chosen = k;
      any = true;
    }
  }
  return any;
}

bool prediction_derivatives(const CalibrationParameters& parameters, const std::vector<double>& theta,
                            const core::EvaluationOptions& options, const PosePrediction& prediction, Eigen::MatrixXd* dx) {
  const core::RobotVariation vary = [&](int j, double delta) {
    std::vector<double> moved = theta;
    moved[static_cast<std::size_t>(j)] += delta;
    return parameters.robot_at(moved);
  };
  return core::pose_derivatives(parameters.robot_at(theta), options.model, prediction.equations(), prediction.pose(), vary,
                               parameters.derivative_steps(), dx);
}

}  // namespace cdpr::studies
