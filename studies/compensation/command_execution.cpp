#include "studies/compensation/command_execution.hpp"

#include <limits>

#include "core/compensation.hpp"
#include "core/degm_problem.hpp"
#include "core/redundant_compensation.hpp"

namespace cdpr::studies {

std::vector<double> standard_lengths(const core::Robot& robot, const core::Vec3& p_des,
                                     const core::EvaluationOptions& options) {
  return core::standard_lengths(robot, p_des, core::desired_rotation(robot, options.model));
}

ExecutedCommand execute_command(const core::Robot& robot, const core::Vec3& p_des, const LengthCommand& command,
                                const core::EvaluationOptions& options) {
  if (!command.three_cables) {
    const core::CommandedLengths commanded{command.lengths, core::Vec3::Zero()};
    const core::RigidResult r = core::solve_every_cable(robot, p_des, core::desired_rotation(robot, options.model), options, &commanded);
    return {r.status, r.p, r.R, r.error, r.orientation_error, r.tensions};
  }
  core::Vec3 L0;
  for (int k = 0; k < 3; ++k) L0[k] = command.lengths[static_cast<std::size_t>(command.set[k])];
  const core::DegmProblem problem = core::make_degm_problem_with_lengths(robot, command.set, L0, options.model);
  const core::SetResult r = core::evaluate_problem(robot, problem, p_des, p_des, options);
  std::vector<double> tensions(command.lengths.size(), std::numeric_limits<double>::quiet_NaN());
  for (int k = 0; k < 3; ++k) tensions[static_cast<std::size_t>(command.set[k])] = r.tensions[k];
  return {r.status, r.p, core::Mat3::Identity(), r.error, 0.0, tensions};
}

bool compensated_command(const core::Robot& model, const core::Vec3& p_des, const core::EvaluationOptions& options,
                         LengthCommand* out) {
  if (core::every_cable_equilibrium(model, options.model)) {
    const core::RedundantCommand c = core::compensate_redundant(model, p_des, core::desired_rotation(model, options.model), options.model);
    *out = LengthCommand{c.compensated, false, {}, {}};
    out->tensions.assign(c.distribution.tensions.data(), c.distribution.tensions.data() + c.distribution.tensions.size());
    return c.holds();
  }
  const core::CompensationResult c = core::compensate_point(model, p_des, options);
  if (!c.feasible()) return false;
  const core::CompensatedSet& s = c.commands[static_cast<std::size_t>(c.chosen)];
  const std::vector<double> none(static_cast<std::size_t>(model.cable_count()), std::numeric_limits<double>::quiet_NaN());
  *out = LengthCommand{none, true, s.set, none};
  for (int k = 0; k < 3; ++k) {
    out->lengths[static_cast<std::size_t>(s.set[k])] = s.compensated[k];
    out->tensions[static_cast<std::size_t>(s.set[k])] = s.tensions[k];
  }
  return true;
}

}  // namespace cdpr::studies
