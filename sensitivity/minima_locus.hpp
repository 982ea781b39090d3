#pragma once

#include <cstddef>
#include <vector>

#include "sensitivity/sweep.hpp"

namespace cdpr::sensitivity {

/// The axis a locus of minima minimises over.
enum class MinimizeOver {
  kY,  ///< for each x[i], the y that minimises g(x[i], y) (e.g. for each r_p the best h)
  kX,  ///< for each y[j], the x that minimises g(x, y[j])
};

/// How the sampled minimum of a line of the map is refined.
enum class Refinement {
  kNone,      ///< the grid node itself
  kParabola,  ///< vertex of the parabola through the minimum and its two neighbours
};

/// One point of a locus of minima, in the map's coordinates.
struct LocusPoint {
  double x = 0.0;      ///< x of the minimum (refined if MinimizeOver::kX)
  double y = 0.0;      ///< y of the minimum (refined if MinimizeOver::kY)
  double value = 0.0;  ///< response there (the parabola's vertex value if refined)
  std::size_t i = 0;   ///< row (x index) of the sampled minimum
  std::size_t j = 0;   ///< column (y index) of the sampled minimum
  /// The sampled minimum lacks a finite neighbour along the minimised axis: it is the
  /// first or last grid node, or next to a cell that is not admissible or failed. Such a
  /// minimum is not refined and the true minimum may lie beyond it.
  bool on_boundary = false;
  bool refined = false;  ///< the parabola refinement was applied
};

/// The minima of a map along one axis, one point per line that has a finite value.
struct MinimaLocus {
  MinimizeOver over = MinimizeOver::kY;
  std::vector<LocusPoint> points;      ///< in increasing order of the fixed coordinate
  std::vector<std::size_t> skipped;    ///< indices of the lines with no finite value
};

/// For each line of the map along the other axis, the argmin along `over` among the
/// finite values (the first one on ties), optionally refined by a parabola through the
/// three neighbouring samples (exact for a response quadratic along the axis; the grid
/// may be unevenly spaced). Refinement is skipped on the boundary and on a flat triple.
/// @throws std::invalid_argument if the axes are empty, not strictly increasing or do not
///         match the size of the values.
MinimaLocus minima_locus(const Map2D& map, MinimizeOver over = MinimizeOver::kY,
                         Refinement refinement = Refinement::kParabola);

/// The x coordinates of the locus points, ready for a line fit.
std::vector<double> locus_x(const MinimaLocus& locus);
/// The y coordinates of the locus points, ready for a line fit.
std::vector<double> locus_y(const MinimaLocus& locus);

}  // namespace cdpr::sensitivity
