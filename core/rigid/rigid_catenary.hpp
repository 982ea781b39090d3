#pragma once
// The rigid platform's equilibrium with sagging cables (docs/sag.md, MODEL.md §9): each cable
// an elastic catenary from its sheave to B_i = p + R b_i (core/sag/catenary_balance.hpp), the
// wrench [F; R^T M] of their end forces and the weight solved by Levenberg-Marquardt in the
// local rotation R = R_k exp([w]x), with the catenaries' implicit Jacobians.

#include <vector>

#include "core/sag/catenary_balance.hpp"
#include "core/rigid/rigid_equilibrium.hpp"

namespace cdpr::core {

/// [F; R^T M] at (p, R) and its Jacobian d/d(p, w) at w = 0; `pulls` receives each cable's.
/// False where a cable is invalid (no catenary reaches and it is not slack).
bool catenary_wrench(const CatenaryBalance& balance, const Vec3& p, const Mat3& R, Vec6* residual, Mat6* jacobian,
                     std::vector<CatenaryPull>* pulls = nullptr);

/// solve_rigid_platform's contract with catenaries, for the unstretched lengths of `problem`:
/// solved from the straight model's equilibrium for the same lengths (then from its starts);
/// tensions are each cable's largest (at its sheave), 0 for a slack one; the stiffness is
/// minus the symmetric part of the wrench's Jacobian.
/// @throws std::invalid_argument as make_catenary_balance and require_catenary_options.
RigidResult solve_rigid_catenary(const Robot& robot, const Frame& frame, const RigidProblem& problem, const Vec3& p_des,
                                 const Mat3& R_des, const EvaluationOptions& options, const CommandedLengths* commanded);

}  // namespace cdpr::core
