#pragma once
// `cdpr point` on a rigid platform (MODEL.md §9): the six-equation equilibrium at one desired
// pose, as text or JSON.

#include <ostream>

#include "core/point_evaluation.hpp"

namespace cdpr::app {

/// Solves the pose p_des with the desired orientation of options.model.orientation and
/// prints it. Returns the exit code (0).
int run_rigid_point(const core::Robot& robot, const core::EvaluationOptions& options, const core::Vec3& p_des,
                    bool json, std::ostream& out);

}  // namespace cdpr::app
