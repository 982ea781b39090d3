#pragma once
// Regular grids of desired poses and axis-aligned boxes (MODEL.md §6).

#include <array>
#include <cstdint>
#include <optional>
#include <vector>

#include "core/robot/robot.hpp"

namespace cdpr::core {

/// Regular grid of nodes origin + (i, j, k) * spacing, i < n[0], j < n[1], k < n[2];
/// node index i + n[0] * (j + n[1] * k).
struct GridSpec {
  Vec3 origin = Vec3::Zero();
  Vec3 spacing = Vec3::Ones();
  std::array<int, 3> n{{1, 1, 1}};

  std::size_t size() const;
  std::size_t index(int i, int j, int k) const;
  Vec3 node(int i, int j, int k) const;
  Vec3 node(std::size_t index) const;
  std::vector<Vec3> nodes() const;
};

/// The grid of nodes spanning [lo, hi] with spacing at most `max_spacing` on every axis.
/// @throws std::invalid_argument when the box is empty or max_spacing <= 0.
GridSpec grid_over_box(const Vec3& lo, const Vec3& hi, double max_spacing);

/// Axis-aligned box.
struct AxisBox {
  Vec3 min = Vec3::Zero();
  Vec3 max = Vec3::Zero();
  double volume() const { return (max - min).prod(); }
  bool contains(const Vec3& p, double tolerance = 1e-12) const;
};

/// Intersection of boxes (empty boxes have zero volume: max clamped to min).
AxisBox intersect(const AxisBox& a, const AxisBox& b);

}  // namespace cdpr::core
