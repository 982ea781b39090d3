#pragma once
// Seeded random poses inside a robot's frame, keyed by (seed, index) so that any subset,
// in any order, on any thread, gets the same points.

#include <cstdint>
#include <vector>

#include "core/robot/robot.hpp"

namespace cdpr::core {

/// Uniform in [0, 1), from a SplitMix64 hash of (seed, index, draw): portable bit for bit.
double keyed_uniform(std::uint64_t seed, std::uint64_t index, std::uint64_t draw);

/// `count` poses uniform in the frame (rejection from its bounding box), shrunk by `margin`
/// m from the walls, floor and ceiling.
std::vector<Vec3> random_frame_points(const Robot& robot, int count, std::uint64_t seed,
                                      double margin = 0.05);

}  // namespace cdpr::core
