#pragma once
// Quasi-random points: the Sobol' sequence (Boost.Random's direction numbers) in the unit
// cube, for integrals that converge faster than with random points.

#include <cstddef>

#include <Eigen/Core>

namespace cdpr::sensitivity {

/// The first n points of the d-dimensional Sobol' sequence in [0, 1)^d, one per row, with
/// 32-bit resolution (exact binary fractions); the first point is the origin.
/// @throws std::invalid_argument for d outside 1..Boost's table, or n of 0.
Eigen::MatrixXd sobol_points(std::size_t n, int dimension);

}  // namespace cdpr::sensitivity
