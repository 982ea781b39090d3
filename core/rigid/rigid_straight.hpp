#pragma once
// The rigid platform's equilibrium with straight cables (MODEL.md §9), on a built problem:
// the catenary solver starts from it.

#include "core/rigid/rigid_equilibrium.hpp"
#include "core/robot/frame.hpp"

namespace cdpr::core {

/// solve_rigid_platform's straight model for `problem` (its unstretched lengths, with
/// `commanded` where given: the solves start from p_des + commanded->start_offset). The
/// cable shape is not read. With `warm`, as solve_rigid_platform.
RigidResult solve_straight_rigid(const Frame& frame, const RigidProblem& problem, const Vec3& p_des,
                                 const Mat3& R_des, const EvaluationOptions& options, RigidJacobian method,
                                 const CommandedLengths* commanded, const RigidStart* warm = nullptr);

}  // namespace cdpr::core
