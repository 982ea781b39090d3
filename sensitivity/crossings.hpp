#pragma once

#include <cstddef>
#include <vector>

#include <Eigen/Core>

#include "sensitivity/sweep.hpp"

namespace cdpr::sensitivity {

/// A position where two sampled curves meet.
struct Crossing {
  double s = 0.0;  ///< position along the path
  double y = 0.0;  ///< common value y1(s) = y2(s), interpolated linearly
  std::size_t segment = 0;  ///< k such that s[k] <= s < s[k + 1] (the last node: k = n - 1)
  bool at_node = false;     ///< y1 = y2 exactly at the sample s[segment]
  /// Sign of the change of y1 - y2 through the crossing: +1 if y1 - y2 goes from negative
  /// to positive, -1 the other way, 0 if the curves touch without changing order, or a
  /// side has no finite sample next to it.
  int direction = 0;
};

/// The crossings of two curves and the segments that could not be examined.
struct Crossings {
  std::vector<Crossing> points;       ///< in increasing s
  std::size_t skipped_segments = 0;   ///< segments with a non-finite sample in y1 or y2
};

/// Where y1(s) and y2(s), sampled on the same strictly increasing s, cross: each segment
/// where d = y1 - y2 changes sign strictly gives s = s_k + (s_k+1 - s_k) d_k / (d_k - d_k+1);
/// each sample with d = 0 exactly gives a crossing at that node (so curves that coincide
/// over several samples give one per sample). Segments with a non-finite sample are
/// skipped and counted.
/// @throws std::invalid_argument if s has fewer than 2 values, is not finite or not
///         strictly increasing, or the sizes differ.
Crossings find_crossings(const std::vector<double>& s, const Eigen::VectorXd& y1,
                         const Eigen::VectorXd& y2);

/// The crossings of two one-parameter sweeps on the same grid (e.g. a response along a
/// path computed at E_min and at E_max).
/// @throws std::invalid_argument if the grids differ, or as the overload on plain data.
Crossings find_crossings(const Sweep1D& curve1, const Sweep1D& curve2);

}  // namespace cdpr::sensitivity
