#pragma once

#include <cstddef>
#include <functional>

#include <Eigen/Core>

#include "sensitivity/golden_section.hpp"
#include "sensitivity/sweep.hpp"

namespace cdpr::sensitivity {

/// The smallest finite value of a map over the grid nodes of a feasible field.
struct GridOptimum {
  bool found = false;  ///< some feasible node holds a finite value; the fields below are set
  double x = 0.0;
  double y = 0.0;
  double value = 0.0;
  std::size_t i = 0;  ///< row (x index)
  std::size_t j = 0;  ///< column (y index)
  /// One of the four grid neighbours is outside the field; beyond the grid edge the
  /// neighbour is placed one spacing further out, so a field edge that coincides with the
  /// grid edge is a boundary too.
  bool on_field_boundary = false;
  bool on_grid_edge = false;       ///< first or last node along x or y
  std::size_t feasible_nodes = 0;  ///< nodes inside the field
  std::size_t non_finite = 0;      ///< feasible nodes holding NaN (not evaluated or failed)
};

/// Minimum of the map over the nodes (x[i], y[j]) for which field(x, y) holds, e.g.
/// 100 <= h <= 150, 35 <= r_p <= 98, h >= r_p. The first node in column-major order wins
/// ties. Feasible nodes without a finite value are counted in `non_finite`, never used.
/// An empty predicate makes the whole grid feasible.
/// @throws std::invalid_argument if the map's shape is inconsistent or no grid node lies
///         in the field.
GridOptimum constrained_optimum(const Map2D& map, const CellPredicate& field);

/// Controls of the minimisation along a segment.
struct LineSearchOptions {
  GoldenSectionOptions golden;        ///< tolerance in units of distance along the segment
  std::size_t field_samples = 1001;  ///< samples that locate the part inside the field
};

/// Minimum of a response along a segment, restricted to a feasible field.
struct SegmentMinimum {
  bool found = false;  ///< a point of the field with a finite response was found
  double x = 0.0;
  double y = 0.0;
  double value = 0.0;
  double s = 0.0;                  ///< distance from the segment's start
  bool on_field_boundary = false;  ///< within the tolerance of where the segment leaves the field
  bool at_segment_end = false;     ///< within the tolerance of the segment's start or end
  bool converged = false;          ///< every golden-section search converged
  std::size_t intervals = 0;       ///< separate feasible intervals searched
};

/// Minimum of response(x, y) along the segment from `start` to `end`, inside the field.
/// The segment is sampled at options.field_samples evenly spaced points; each run of
/// feasible samples is widened to the field's edge by bisection and searched by golden
/// section (golden_section_minimize); the best of the runs is returned. The response is
/// assumed unimodal on each run. An empty predicate makes the whole segment feasible.
/// @throws std::invalid_argument if the response is empty, a coordinate is not finite,
///         the segment has zero length, field_samples < 2, or the golden-section options
///         are invalid.
SegmentMinimum minimize_on_segment(const std::function<double(double, double)>& response,
                                   const Eigen::Vector2d& start, const Eigen::Vector2d& end,
                                   const CellPredicate& field = {},
                                   const LineSearchOptions& options = {});

/// Minimum of response(x, slope x) for x_lo <= x <= x_hi inside the field: the optimum on
/// the fitted locus h = slope r_p. Same as minimize_on_segment from (x_lo, slope x_lo) to
/// (x_hi, slope x_hi); the tolerance is a distance along the line.
/// @throws std::invalid_argument if slope, x_lo or x_hi is not finite, x_lo >= x_hi, or as
///         minimize_on_segment.
SegmentMinimum minimize_on_origin_line(const std::function<double(double, double)>& response,
                                       double slope, double x_lo, double x_hi,
                                       const CellPredicate& field = {},
                                       const LineSearchOptions& options = {});

}  // namespace cdpr::sensitivity
