#pragma once
// Top-view convex polygon of a robot's pulleys: frame checks and envelope area.

#include <Eigen/Core>
#include <vector>

namespace cdpr::core {

/// Convex hull of a set of 2-D points, counter-clockwise (Andrew's monotone chain).
class ConvexPolygon {
 public:
  explicit ConvexPolygon(std::vector<Eigen::Vector2d> points);

  /// True when q is inside or within `tolerance` (m) of the boundary.
  bool contains(const Eigen::Vector2d& q, double tolerance) const;
  double area() const;
  const std::vector<Eigen::Vector2d>& vertices() const { return vertices_; }

 private:
  std::vector<Eigen::Vector2d> vertices_;
};

/// z-component of (b - a) x (c - a): > 0 when a, b, c turn counter-clockwise.
inline double cross_2d(const Eigen::Vector2d& a, const Eigen::Vector2d& b,
                       const Eigen::Vector2d& c) {
  return (b.x() - a.x()) * (c.y() - a.y()) - (b.y() - a.y()) * (c.x() - a.x());
}

}  // namespace cdpr::core
