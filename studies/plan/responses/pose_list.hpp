#pragma once
// The poses a response measures the error at (errors_at, mean_error_at): read from its
// points key and checked inside the robot's frame.

#include <vector>

#include "core/robot/robot.hpp"

namespace cdpr::studies {

class Section;
struct ResponseCheck;

/// points = [[x, y, z], ...], at least one. @throws std::invalid_argument, located.
std::vector<core::Vec3> read_poses(const Section& s);

/// @throws std::invalid_argument "WHAT: ..." for the first pose outside the frame.
void require_poses_inside(const std::vector<core::Vec3>& poses, const ResponseCheck& check);

}  // namespace cdpr::studies
