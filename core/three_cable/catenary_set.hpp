#pragma once
// One three-cable set with sagging cables (docs/sag.md): the force balance of
// core/sag/catenary_balance.hpp, started from the straight set's equilibrium.

#include "core/model/evaluation_options.hpp"
#include "core/robot/robot.hpp"
#include "core/three_cable/degm_problem.hpp"
#include "core/three_cable/set_result.hpp"

namespace cdpr::core {

/// One three-cable set of `problem` (its cables and unstretched lengths) with catenaries,
/// solved from the straight model's equilibrium of the set (or `start` where it has none),
/// classified as evaluate_straight_set does: kInaccessible where a catenary fails or p is not
/// below the set's pulleys, kNotConverged above kForceTolerance (SetResult::residual is the
/// force residual, N), then the tension limits on each cable's largest tension (at its sheave).
/// @throws std::invalid_argument for --tension-at desired (the catenary model checks the
///         tensions where the platform rests), or as make_catenary_balance.
SetResult evaluate_catenary_set(const Robot& robot, const DegmProblem& problem, const Vec3& p_des, const Vec3& start,
                                const EvaluationOptions& options);

}  // namespace cdpr::core
