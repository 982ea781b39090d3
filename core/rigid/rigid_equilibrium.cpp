#include "core/rigid/rigid_equilibrium.hpp"

#include <stdexcept>

#include "core/rigid/rigid_catenary.hpp"
#include "core/rigid/rigid_straight.hpp"
#include "core/robot/frame.hpp"

namespace cdpr::core {

RigidResult solve_rigid_platform(const Robot& robot, const Vec3& p_des, const Mat3& R_des,
                                 const EvaluationOptions& options, RigidJacobian method,
                                 const CommandedLengths* commanded, const RigidStart* warm) {
  if (!options.model.elastic) {
    throw std::invalid_argument("the rigid-platform model needs elastic cables: with rigid cables the commanded "
                                "lengths over-determine the pose");
  }
  require_valid_rpy(rpy_from_rotation(R_des), "desired orientation");
  if (commanded != nullptr && warm != nullptr) {
    throw std::invalid_argument("a rigid platform's warm start is for the standard command: given lengths start from "
                                "p_des plus their start offset");
  }
  const Frame frame(robot);
  frame.require(p_des);
  RigidProblem problem = make_rigid_problem(robot, p_des, R_des, options.model.exact_dr);
  if (commanded != nullptr) use_commanded_lengths(robot, *commanded, &problem);
  switch (options.model.cable_shape) {
    case CableShape::kStraight:
      return solve_straight_rigid(frame, problem, p_des, R_des, options, method, commanded, warm);
    case CableShape::kCatenary:
      if (method != RigidJacobian::kAnalytic) {
        throw std::invalid_argument("--cable-model catenary: the rigid platform's wrench is differentiated by the "
                                    "catenaries' implicit Jacobians (method analytic) only");
      }
      return solve_rigid_catenary(robot, frame, problem, p_des, R_des, options, commanded);
  }
  throw std::logic_error("solve_rigid_platform: unknown cable shape");
}

}  // namespace cdpr::core
