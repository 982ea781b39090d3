#pragma once
// Morris screening (Morris 1991, with Campolongo's mu*): r one-at-a-time trajectories on a
// p-level grid of the unit cube; each step moves one input by Delta = p / (2 (p - 1)), and
// the elementary effect of that input is the change of f over Delta. mu* (the mean of
// |EE|) ranks the inputs, sigma tells interactions and nonlinearity.

#include <cstdint>
#include <vector>

#include <Eigen/Core>

namespace cdpr::sensitivity {

struct MorrisDesign {
  int dimension = 0, trajectories = 0, levels = 4;
  double delta = 0.0;
  Eigen::MatrixXd points;  ///< r (d + 1) rows in [0, 1]^d: trajectory t is rows t (d + 1) ...
  /// For each trajectory and step k (1..d): the input moved and the direction (+1 or -1).
  std::vector<int> moved;
  std::vector<int> direction;
};

/// @throws std::invalid_argument for d < 1, r < 2 or an odd or < 2 number of levels.
MorrisDesign morris_design(int dimension, int trajectories, int levels, std::uint64_t seed);

struct MorrisIndex {
  double mu = 0.0, mu_star = 0.0, sigma = 0.0;
};

/// The indices from y = f(design.points), in row order; effects in units of f per unit of
/// the unit cube. @throws std::invalid_argument for a wrong size or a non-finite value.
std::vector<MorrisIndex> morris_indices(const MorrisDesign& design, const Eigen::VectorXd& y);

}  // namespace cdpr::sensitivity
