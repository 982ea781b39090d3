#include "studies/index/quadratic_cell.hpp"

#include <algorithm>

#include <stdexcept>

namespace cdpr::studies {

std::array<std::size_t, 27> QuadraticCell::nodes(const core::GridSpec& lattice) const {
  std::array<std::size_t, 27> out{};
  for (int c = 0; c < 3; ++c) {
    for (int b = 0; b < 3; ++b) {
      for (int a = 0; a < 3; ++a) {
        out[static_cast<std::size_t>(a + 3 * b + 9 * c)] =
            lattice.index(first[0] + stride * a, first[1] + stride * b, first[2] + stride * c);
      }
    }
  }
  return out;
}

core::AxisBox QuadraticCell::box(const core::GridSpec& lattice) const {
  return {lattice.node(first[0], first[1], first[2]),
          lattice.node(first[0] + 2 * stride, first[1] + 2 * stride, first[2] + 2 * stride)};
}

std::vector<QuadraticCell> lattice_cells(const core::GridSpec& lattice, int stride) {
  std::array<int, 3> per_axis{};
  for (int k = 0; k < 3; ++k) {
    if (stride < 1 || (lattice.n[k] - 1) % (2 * stride) != 0) {
      throw std::invalid_argument("lattice_cells: the lattice is not made of cells of this stride");
    }
    per_axis[k] = (lattice.n[k] - 1) / (2 * stride);
  }
  std::vector<QuadraticCell> cells;
  for (int z = 0; z < per_axis[2]; ++z) {
    for (int y = 0; y < per_axis[1]; ++y) {
      for (int x = 0; x < per_axis[0]; ++x) cells.push_back({{2 * stride * x, 2 * stride * y, 2 * stride * z}, stride});
    }
  }
  return cells;
}

namespace {

// Lagrange polynomials of the nodes 0, 1/2, 1 at t.
std::array<double, 3> basis_1d(double t) {
  return {2.0 * (t - 0.5) * (t - 1.0), -4.0 * t * (t - 1.0), 2.0 * t * (t - 0.5)};
}

// x_a y_b z_c in the node order a + 3 b + 9 c.
std::array<double, 27> tensor(const std::array<double, 3>& x, const std::array<double, 3>& y,
                              const std::array<double, 3>& z) {
  std::array<double, 27> out{};
  for (int c = 0; c < 3; ++c) {
    for (int b = 0; b < 3; ++b) {
      for (int a = 0; a < 3; ++a) out[static_cast<std::size_t>(a + 3 * b + 9 * c)] = x[a] * y[b] * z[c];
    }
  }
  return out;
}

}  // namespace

std::array<double, 27> quadratic_basis(const core::Vec3& u) {
  return tensor(basis_1d(u.x()), basis_1d(u.y()), basis_1d(u.z()));
}

std::array<double, 27> simpson_weights() {
  constexpr std::array<double, 3> w{1.0 / 6.0, 4.0 / 6.0, 1.0 / 6.0};
  return tensor(w, w, w);
}

std::pair<double, double> interpolant_bounds(const std::array<double, 27>& values) {
  // Lebesgue constant of the 1-D quadratic on nodes 0, 1/2, 1: 1.25 (at 1/4 and 3/4).
  constexpr double kNegativePart = (1.25 * 1.25 * 1.25 - 1.0) / 2.0;
  const auto [lo, hi] = std::minmax_element(values.begin(), values.end());
  const double spread = *hi - *lo;
  return {*lo - kNegativePart * spread, *hi + kNegativePart * spread};
}

}  // namespace cdpr::studies
