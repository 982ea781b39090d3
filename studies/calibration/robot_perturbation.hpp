#pragma once
// A "true" robot for planning and testing a campaign: the nominal with its pulley points,
// length offsets and Young's moduli moved at random within given bounds (docs/calibration.md).

#include <cstdint>

#include "core/robot/robot.hpp"

namespace cdpr::studies {

struct Perturbation {
  double pulley_points = 0.0;   ///< each coordinate of each A_i moved uniformly in +-this, m (the winch follows in x, y)
  double length_offsets = 0.0;  ///< each cable's offset uniform in +-this, m
  double young_modulus = 0.0;   ///< each cable's E times 1 + u, u uniform in +-this
};

/// The nominal perturbed, from `seed` (core::keyed_uniform: the same robot on every machine).
/// @throws std::invalid_argument for a negative or non-finite bound, or a result that is not a
///         valid robot.
core::Robot perturbed_robot(const core::Robot& nominal, const Perturbation& perturbation, std::uint64_t seed);

}  // namespace cdpr::studies
