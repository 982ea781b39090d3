#pragma once
// One three-cable set with straight cables (MODEL.md §5-6): DEGM_E solved and classified.

#include "core/model/evaluation_options.hpp"
#include "core/robot/robot.hpp"
#include "core/three_cable/degm_problem.hpp"
#include "core/three_cable/set_result.hpp"

namespace cdpr::core {

/// The set of `problem` solved from `start`, its error measured from p_des: kInaccessible where a
/// tangent construction fails at p_des or the solution is not below every active sheave centre,
/// kNotConverged, then the tension limits (at the solved or the desired pose, --tension-at).
/// The cable shape is not read: this is the straight model, whatever options.model says.
SetResult evaluate_straight_set(const Robot& robot, const DegmProblem& problem, const Vec3& p_des, const Vec3& start,
                                const EvaluationOptions& options);

}  // namespace cdpr::core
