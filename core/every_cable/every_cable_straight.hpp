#pragma once
// The every-cable equilibrium of a point mass with straight cables (MODEL.md §8), on a built
// problem: the catenary solver starts from it.

#include "core/every_cable/every_cable_equilibrium.hpp"
#include "core/every_cable/every_cable_problem.hpp"
#include "core/robot/frame.hpp"

namespace cdpr::core {

/// solve_every_cable's straight model for `problem` (its unstretched lengths, with `commanded`
/// where given: the solves from p_des start from p_des + commanded->start_offset). The cable
/// shape is not read.
EveryCableResult solve_straight_every_cable(const Robot& robot, const Frame& frame, const EveryCableProblem& problem,
                                         const Vec3& p_des, const EvaluationOptions& options, EveryCableMethod method,
                                         const CommandedLengths* commanded);

}  // namespace cdpr::core
