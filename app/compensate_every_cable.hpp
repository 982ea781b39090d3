#pragma once
// `cdpr compensate` on a redundant robot (--cables all, a rigid platform): every cable's
// standard and compensated length, the planned tensions, and the pose each command reaches.

#include <ostream>

#include "core/three_cable/point_evaluation.hpp"

namespace cdpr::app {

/// Compensates p_des with the desired orientation of options.model.orientation and prints it,
/// as text or JSON. Returns the exit code (0).
int run_every_cable_compensation(const core::Robot& robot, const core::EvaluationOptions& options, const core::Vec3& p_des,
                               bool json, std::ostream& out);

}  // namespace cdpr::app
