#pragma once
// Robots and random poses shared by the core tests.

#include <string>

#include "core/random_points.hpp"
#include "core/robot.hpp"

namespace cdpr::test {

/// A preset with the given joint and pulley (h, r_p in m); joint none zeroes both.
inline core::Robot make_robot(const std::string& preset, core::Joint joint, double h = 0.1,
                              double r_p = 0.0665) {
  core::Robot robot = core::preset_robot(preset);
  robot.pulley = {joint, joint == core::Joint::kNone ? 0.0 : h,
                  joint == core::Joint::kNone ? 0.0 : r_p};
  return robot;
}

}  // namespace cdpr::test
