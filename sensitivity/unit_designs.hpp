#pragma once
// Points in the unit cube [0, 1)^d for sampling inputs: plain Monte Carlo and Latin
// hypercube from a seeded std::mt19937_64 (a generator the standard fixes bit for bit, so
// the same seed gives the same points everywhere); Sobol' points are in sobol_points.hpp.

#include <cstddef>
#include <cstdint>

#include <Eigen/Core>

namespace cdpr::sensitivity {

/// n independent uniform points, one per row.
/// @throws std::invalid_argument for n = 0 or d < 1.
Eigen::MatrixXd monte_carlo_points(std::size_t n, int dimension, std::uint64_t seed);

/// n points, one in each of the n slices of every coordinate (a random permutation per
/// column, a uniform position within the slice).
/// @throws std::invalid_argument for n = 0 or d < 1.
Eigen::MatrixXd latin_hypercube_points(std::size_t n, int dimension, std::uint64_t seed);

}  // namespace cdpr::sensitivity
