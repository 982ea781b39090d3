#include "core/cable_sets.hpp"

#include <cmath>

#include "core/convex_hull.hpp"

namespace cdpr::core {

std::vector<CableSet> candidate_sets(const Robot& robot, const Vec3& p_des) {
  const int m = robot.cable_count();
  if (m == 3) return {CableSet{0, 1, 2}};
  constexpr double kEdgeTolerance = 1e-9;  // m
  const Eigen::Vector2d q(p_des.x(), p_des.y());
  auto top = [&](int i) { return Eigen::Vector2d(robot.pulleys[i].x(), robot.pulleys[i].y()); };
  std::vector<CableSet> sets;
  for (int i = 0; i < m; ++i) {
    for (int j = i + 1; j < m; ++j) {
      for (int k = j + 1; k < m; ++k) {
        const double twice_area = cross_2d(top(i), top(j), top(k));
        if (std::abs(twice_area) < kEdgeTolerance) continue;  // degenerate triangle
        const double sign = twice_area > 0 ? 1.0 : -1.0;
        const int corners[3] = {i, j, k};
        bool inside = true;
        for (int e = 0; e < 3 && inside; ++e) {
          const Eigen::Vector2d a = top(corners[e]);
          const Eigen::Vector2d b = top(corners[(e + 1) % 3]);
          inside = sign * cross_2d(a, b, q) / (b - a).norm() >= -kEdgeTolerance;
        }
        if (inside) sets.push_back({i, j, k});
      }
    }
  }
  return sets;
}

std::string set_label(const CableSet& set) {
  std::string label = "A";
  for (int i : set) label += std::to_string(i + 1);
  return label;
}

}  // namespace cdpr::core
