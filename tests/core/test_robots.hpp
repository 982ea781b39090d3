#pragma once
// Robots and random poses shared by the core tests.

#include <cmath>
#include <cstdint>
#include <string>
#include <vector>

#include "core/robot/random_points.hpp"
#include "core/robot/robot.hpp"

namespace cdpr::test {

/// A preset with the given joint and pulley (h, r_p in m); joint none zeroes both.
inline core::Robot make_robot(const std::string& preset, core::Joint joint, double h = 0.1,
                              double r_p = 0.0665) {
  core::Robot robot = core::preset_robot(preset);
  robot.pulley = {joint, joint == core::Joint::kNone ? 0.0 : h,
                  joint == core::Joint::kNone ? 0.0 : r_p};
  return robot;
}

/// Desired poses 0.5 m apart in x, y in [-1.5, 1.5] and z in [0.5, 3.5] (7 x 7 x 7), a box
/// inside CDPR4's and CDPR3's frames.
inline std::vector<core::Vec3> half_metre_box() {
  std::vector<core::Vec3> points;
  for (double x = -1.5; x <= 1.5 + 1e-9; x += 0.5) {
    for (double y = -1.5; y <= 1.5 + 1e-9; y += 0.5) {
      for (double z = 0.5; z <= 3.5 + 1e-9; z += 0.5) points.emplace_back(x, y, z);
    }
  }
  return points;
}

// A random robot of the paper's family: pulleys on a ring at a random height, 3 to 5 cables.
inline core::Robot random_robot(std::uint64_t seed) {
  core::Robot robot;
  robot.name = "random";
  const int m = 3 + static_cast<int>(core::keyed_uniform(seed, 0, 0) * 3);
  const double height = 3.0 + 3.0 * core::keyed_uniform(seed, 0, 1);
  const double winch_z = core::keyed_uniform(seed, 0, 2);
  for (int i = 0; i < m; ++i) {
    const double angle = 2 * M_PI * (i + 0.3 * core::keyed_uniform(seed, 1, i)) / m;
    const double radius = 3.0 + core::keyed_uniform(seed, 2, i);
    robot.pulleys.emplace_back(radius * std::cos(angle), radius * std::sin(angle), height);
    robot.winches.emplace_back(radius * std::cos(angle), radius * std::sin(angle), winch_z);
  }
  robot.platform_mass = 100 + 400 * core::keyed_uniform(seed, 3, 0);
  robot.cable.young_modulus = 60e9 + 80e9 * core::keyed_uniform(seed, 3, 1);
  const double r_p = 0.01 + 0.09 * core::keyed_uniform(seed, 3, 2);
  const double h = r_p + 0.12 * core::keyed_uniform(seed, 3, 3);
  const int joint = static_cast<int>(core::keyed_uniform(seed, 3, 4) * 3);
  robot.pulley = {static_cast<core::Joint>(joint), joint == 0 ? 0.0 : h, joint == 0 ? 0.0 : r_p};
  core::validate(robot);
  return robot;
}

}  // namespace cdpr::test
