#include "core/compensation/three_cable_compensation.hpp"

#include <limits>
#include <stdexcept>

#include "core/three_cable/cable_sets.hpp"

namespace cdpr::core {

bool CompensatedSet::holds(double max_tension) const {
  return valid && tensions.minCoeff() > -kZeroTension && tensions.maxCoeff() <= max_tension;
}

void require_straight_compensation(const ModelOptions& model) {
  if (model.cable_shape != CableShape::kCatenary) return;
  throw std::invalid_argument("compensation with --cable-model catenary is not available: the compensated lengths "
                              "stretch to the straight path (L0 = L_TE / (1 + eps(t))), which a sagging cable does not "
                              "follow; use --cable-model straight");
}

CompensatedSet compensate_set(const Robot& robot, const CableSet& set, const Vec3& p_des, const ModelOptions& options) {
  require_straight_compensation(options);
  CompensatedSet out;
  out.set = set;
  const DegmProblem problem = make_degm_problem(robot, set, p_des, options);
  for (int k = 0; k < 3; ++k) out.standard[k] = standard_length<double>(robot.pulleys[set[k]], robot.winches[set[k]], p_des);
  out.compensated.setConstant(std::numeric_limits<double>::quiet_NaN());
  // The extended model at p_des: its path lengths and the statics with its directions.
  const DegmState<double> at_desired = evaluate_degm<double>(problem, p_des);
  if (!at_desired.valid) return out;
  out.valid = true;
  out.tensions = at_desired.tensions;
  for (int k = 0; k < 3; ++k) {
    // The unstretched length wanted, less what the cable's encoder adds to the command.
    out.compensated[k] = at_desired.cables[k].L_TE / (1.0 + problem.laws[k].strain(at_desired.tensions[k])) -
                         robot.length_offset(set[k]);
  }
  return out;
}

namespace {

// The commanded set: the largest smallest tension among the sets that hold and are feasible.
int commanded_set(const CompensationResult& r, double max_tension) {
  const std::vector<CompensatedSet>& commands = r.commands;
  int chosen = -1;
  for (std::size_t i = 0; i < commands.size(); ++i) {
    if (!commands[i].holds(max_tension) || !r.reached[i].feasible()) continue;
    if (chosen < 0 || commands[i].tensions.minCoeff() > commands[static_cast<std::size_t>(chosen)].tensions.minCoeff()) {
      chosen = static_cast<int>(i);
    }
  }
  return chosen;
}

}  // namespace

CompensationResult compensate_point(const Robot& robot, const Vec3& p_des, const EvaluationOptions& options,
                                    const Vec3& start_offset) {
  require_inside_frame(robot, p_des);
  CompensationResult result;
  result.p_des = p_des;
  for_each_candidate_set(robot, p_des, [&](const CableSet& set) {
    const CompensatedSet command = compensate_set(robot, set, p_des, options.model);
    result.commands.push_back(command);
    if (command.valid) {
      const DegmProblem problem = make_degm_problem_with_lengths(robot, set, command.compensated, options.model);
      result.reached.push_back(evaluate_problem(robot, problem, p_des, p_des + start_offset, options));
    } else {
      SetResult inaccessible;
      inaccessible.set = set;
      inaccessible.p = p_des;
      inaccessible.status = SetStatus::kInaccessible;
      result.reached.push_back(inaccessible);
    }
  });
  result.chosen = commanded_set(result, robot.cable.max_tension);
  return result;
}

}  // namespace cdpr::core
