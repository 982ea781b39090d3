#include "studies/compensation/command_execution.hpp"

#include <limits>

#include "core/equilibrium/equilibrium_model.hpp"

namespace cdpr::studies {

std::vector<double> standard_lengths(const core::Robot& robot, const core::Vec3& p_des,
                                     const core::EvaluationOptions& options) {
  return core::standard_lengths(robot, p_des, core::desired_rotation(robot, options.model));
}

ExecutedCommand execute_command(const core::Robot& robot, const core::Vec3& p_des, const LengthCommand& command,
                                const core::EvaluationOptions& options) {
  const core::EquilibriumModel model(robot, options);
  const std::optional<core::CableSet> set = command.three_cables ? std::optional<core::CableSet>(command.set) : std::nullopt;
  const core::Equilibrium e = model.solve(core::Command(p_des, command.lengths, set));
  return {e.status, e.p, e.R, e.error, e.orientation_error, e.tensions};
}

bool compensated_command(const core::Robot& model, const core::Vec3& p_des, const core::EvaluationOptions& options,
                         LengthCommand* out) {
  const std::optional<core::CompensatedCommand> c = core::EquilibriumModel(model, options).compensate(p_des);
  if (!c) return false;
  *out = LengthCommand{c->command.lengths, c->command.set.has_value(), c->command.set.value_or(core::CableSet{}), c->planned};
  return true;
}

}  // namespace cdpr::studies
