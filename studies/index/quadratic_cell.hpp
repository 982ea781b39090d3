#pragma once
// Cells of 3 x 3 x 3 nodes of a regular lattice: the tensor quadratic interpolation, and the
// tensor Simpson rule on one cell.

#include <array>

#include "core/workspace/workspace.hpp"

namespace cdpr::studies {

/// A cell of a lattice: nodes first + stride * (a, b, c), a, b, c in {0, 1, 2}.
struct QuadraticCell {
  std::array<int, 3> first{};
  int stride = 1;

  /// Lattice indices of the 27 nodes, in the order a + 3 b + 9 c.
  std::array<std::size_t, 27> nodes(const core::GridSpec& lattice) const;
  /// The box the cell spans.
  core::AxisBox box(const core::GridSpec& lattice) const;
};

/// The cells of a lattice of 2 K stride + 1 nodes per axis at one stride, K^3 of them, in the
/// order x fastest.
std::vector<QuadraticCell> lattice_cells(const core::GridSpec& lattice, int stride);

/// The 27 Lagrange basis values at u in [0, 1]^3 (nodes at 0, 1/2 and 1 on every axis), in
/// the node order of QuadraticCell::nodes: sum_i basis_i f_i interpolates f.
std::array<double, 27> quadratic_basis(const core::Vec3& u);

/// The tensor Simpson weights (1/6, 4/6, 1/6 per axis), summing to 1, in the same order:
/// they integrate the interpolant of quadratic_basis exactly.
std::array<double, 27> simpson_weights();

/// Bounds of the interpolant of `values` over the whole cell: the quadratic Lagrange basis
/// sums to 1 and its negative part to at most (1.25^3 - 1) / 2, so the interpolant stays
/// within min - 0.477 (max - min) and max + 0.477 (max - min).
std::pair<double, double> interpolant_bounds(const std::array<double, 27>& values);

}  // namespace cdpr::studies
