#pragma once
// What the surrogate rules share: the integrals they sum cell by cell, in a fixed order, the
// quasi-random points of a cell with their basis values, and the cell-in-frame test.

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include <Eigen/Core>
#include <array>
#include <vector>

#include "core/robot/frame.hpp"
#include "engine/thread_hand_over.hpp"
#include "studies/index/global_index.hpp"
#include "studies/index/quadratic_cell.hpp"

namespace cdpr::studies {

/// The lattice strides of the two levels a surrogate rule compares: every node, every other node.
inline constexpr int kFineStride = 1, kCoarseStride = 2;

/// Integrals over a cell (or a box) of the error and the orientation error where feasible
/// (m^4, rad m^3), and of the feasible indicator (m^3).
struct CellSums {
  double error = 0.0, orientation = 0.0, feasible = 0.0;

  CellSums& operator+=(const CellSums& other) {
    error += other.error, orientation += other.orientation, feasible += other.feasible;
    return *this;
  }
  CellSums scaled(double factor) const { return {error * factor, orientation * factor, feasible * factor}; }
  /// The mean error and orientation error over the feasible part (NaN when none is).
  double mean_error() const;
  double mean_orientation() const;
};

/// The sum of cell(c) over `cells`, computed in parallel and added in the cells' order: the
/// same bits whatever the thread count.
template <typename CellIntegral>
CellSums sum_over_cells(const std::vector<QuadraticCell>& cells, CellIntegral cell) {
  std::vector<CellSums> sums(cells.size());
  engine::parallel_for_handed_over(tbb::blocked_range<std::size_t>(0, cells.size()),
                                   [&](const tbb::blocked_range<std::size_t>& r) {
                                     for (std::size_t c = r.begin(); c != r.end(); ++c) sums[c] = cell(cells[c]);
                                   });
  CellSums total;
  for (const CellSums& s : sums) total += s;
  return total;
}

/// The quasi-random (Sobol') points of the unit cell and the quadratic basis at each.
struct CellSamples {
  explicit CellSamples(int samples);
  std::vector<core::Vec3> unit;
  std::vector<std::array<double, 27>> basis;
};

/// A surrogate rule's index from its sums on the fine and the coarse cells (the error
/// estimate their difference), with the lattice nodes' records (feasible, left out, by
/// status); the orientation index too when `orientation`. Solves are the rule's to count.
GlobalIndex surrogate_result(const CellSums& fine, const CellSums& coarse, const core::AxisBox& box,
                             const std::vector<PointRecord>& nodes, bool orientation);

/// The lattice of a surrogate rule with K cells per axis: (2K+1)^3 nodes spanning `box`.
core::GridSpec surrogate_lattice(const core::AxisBox& box, int cells);

/// The interpolated value sum_i basis_i values_i.
double interpolate(const std::array<double, 27>& basis, const std::array<double, 27>& values);

/// Four interpolants of a cell, one a column (an error and three tensions).
using Interpolants = Eigen::Matrix<double, 27, 4>;

/// The four at once: Eigen's vectorised product, the batch of `cdpr bench index` (its sums
/// associate differently from interpolate()'s, equal within rounding).
inline Eigen::Vector4d interpolate4(const std::array<double, 27>& basis, const Interpolants& values) {
  return values.transpose() * Eigen::Map<const Eigen::Matrix<double, 27, 1>>(basis.data());
}

/// The first of them alone, vectorised the same way.
inline double interpolate_first(const std::array<double, 27>& basis, const Interpolants& values) {
  return values.col(0).dot(Eigen::Map<const Eigen::Matrix<double, 27, 1>>(basis.data()));
}

/// The cell lies in the frame when its corners do (the frame is a convex prism).
bool inside_frame(const core::Frame& frame, const core::AxisBox& box);

}  // namespace cdpr::studies
