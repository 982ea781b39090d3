#pragma once
// The text form of a pose in the commands' human-readable output.

#include <string>

#include "core/robot/robot.hpp"

namespace cdpr::app {

/// "(x, y, z)" in m, to the micrometre.
std::string format_point(const core::Vec3& p);

}  // namespace cdpr::app
