#include "core/every_cable/every_cable_equilibrium.hpp"

#include <stdexcept>

#include "core/every_cable/every_cable_catenary.hpp"
#include "core/every_cable/every_cable_problem.hpp"
#include "core/every_cable/every_cable_straight.hpp"
#include "core/robot/frame.hpp"

namespace cdpr::core {

bool energy_is_equilibrium(const Robot& robot, const ModelOptions& model) {
  return model.elastic && (!has_exact_equilibrium(robot) || model.exact_dr);
}

EveryCableResult solve_every_cable(const Robot& robot, const Vec3& p_des, const EvaluationOptions& options,
                                EveryCableMethod method, const CommandedLengths* commanded) {
  if (!options.model.elastic) {
    throw std::invalid_argument("the all-cable model needs elastic cables: with rigid cables the commanded lengths "
                                "over-determine the pose (use --cables best3 with --rigid)");
  }
  const Frame frame(robot);  // built once per pose: the hull is the costly part
  frame.require(p_des);
  if (method == EveryCableMethod::kEnergy && !energy_is_equilibrium(robot, options.model)) {
    throw std::invalid_argument("the potential energy is stationary at the equilibrium only for SR pulleys or exact DR "
                                "(--exact-dr); with the bisector DR solve the force balance");
  }
  EveryCableProblem problem = make_every_cable_problem(robot, p_des, options.model.exact_dr);
  if (commanded != nullptr) use_commanded_lengths(robot, *commanded, &problem);
  switch (options.model.cable_shape) {
    case CableShape::kStraight:
      return solve_straight_every_cable(robot, frame, problem, p_des, options, method, commanded);
    case CableShape::kCatenary:
      if (method != EveryCableMethod::kForceBalance) {
        throw std::invalid_argument("--cable-model catenary: the all-cable balance is solved with its implicit "
                                    "Jacobian (method force-balance) only");
      }
      return solve_catenary_every_cable(robot, frame, problem, p_des, options, commanded);
  }
  throw std::logic_error("solve_every_cable: unknown cable shape");
}

}  // namespace cdpr::core
