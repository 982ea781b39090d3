#pragma once
// The every-cable equilibrium of a point mass with sagging cables (docs/sag.md): the force
// balance of core/sag/catenary_balance.hpp, started from the straight model's equilibria.

#include "core/every_cable/every_cable_equilibrium.hpp"
#include "core/every_cable/every_cable_problem.hpp"
#include "core/robot/frame.hpp"

namespace cdpr::core {

/// The all-cable equilibrium (solve_every_cable's contract) with catenaries, solved from the
/// straight model's all-cable equilibrium for the same lengths, then from each three-cable
/// set's straight one, until one converges; tensions are each cable's largest (at its sheave),
/// 0 for a slack one. `problem` holds the unstretched lengths.
/// @throws std::invalid_argument as make_catenary_balance.
EveryCableResult solve_catenary_every_cable(const Robot& robot, const Frame& frame, const EveryCableProblem& problem,
                                         const Vec3& p_des, const EvaluationOptions& options,
                                         const CommandedLengths* commanded);

}  // namespace cdpr::core
