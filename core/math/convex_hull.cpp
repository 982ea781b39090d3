#include "core/math/convex_hull.hpp"

#include <algorithm>

namespace cdpr::core {

ConvexPolygon::ConvexPolygon(std::vector<Eigen::Vector2d> points) {
  std::sort(points.begin(), points.end(), [](const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
    return a.x() < b.x() || (a.x() == b.x() && a.y() < b.y());
  });
  const int n = static_cast<int>(points.size());
  if (n < 3) {
    vertices_ = points;
    return;
  }
  std::vector<Eigen::Vector2d> hull(2 * n);
  int k = 0;
  for (int i = 0; i < n; ++i) {
    while (k >= 2 && cross_2d(hull[k - 2], hull[k - 1], points[i]) <= 0) --k;
    hull[k++] = points[i];
  }
  for (int i = n - 2, lower = k + 1; i >= 0; --i) {
    while (k >= lower && cross_2d(hull[k - 2], hull[k - 1], points[i]) <= 0) --k;
    hull[k++] = points[i];
  }
  hull.resize(k - 1);
  vertices_ = std::move(hull);
}

bool ConvexPolygon::contains(const Eigen::Vector2d& q, double tolerance) const {
  const int n = static_cast<int>(vertices_.size());
  if (n < 3) return false;
  for (int i = 0; i < n; ++i) {
    const Eigen::Vector2d& a = vertices_[i];
    const Eigen::Vector2d& b = vertices_[(i + 1) % n];
    // Signed distance of q to the edge line, positive inside.
    if (cross_2d(a, b, q) / (b - a).norm() < -tolerance) return false;
  }
  return true;
}

double ConvexPolygon::area() const {
  double twice = 0.0;
  const int n = static_cast<int>(vertices_.size());
  for (int i = 0; i < n; ++i) {
    const Eigen::Vector2d& a = vertices_[i];
    const Eigen::Vector2d& b = vertices_[(i + 1) % n];
    twice += a.x() * b.y() - b.x() * a.y();
  }
  return 0.5 * twice;
}

}  // namespace cdpr::core
