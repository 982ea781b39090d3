#include "core/three_cable/cable_sets.hpp"

#include <algorithm>
#include <array>
#include <cmath>


namespace cdpr::core {

std::vector<CableSet> candidate_sets(const Robot& robot, const Vec3& p_des) {
  std::vector<CableSet> sets;
  for_each_candidate_set(robot, p_des, [&](const CableSet& set) { sets.push_back(set); });
  return sets;
}

std::vector<CableSet> all_cable_sets(const Robot& robot) {
  const int m = robot.cable_count();
  if (m == 3) return {CableSet{0, 1, 2}};
  auto top = [&](int i) { return Eigen::Vector2d(robot.pulleys[i].x(), robot.pulleys[i].y()); };
  std::vector<CableSet> sets;
  for (int i = 0; i < m; ++i) {
    for (int j = i + 1; j < m; ++j) {
      for (int k = j + 1; k < m; ++k) {
        if (std::abs(cross_2d(top(i), top(j), top(k))) >= kCandidateEdgeTolerance) sets.push_back({i, j, k});
      }
    }
  }
  return sets;
}

namespace {

// The projections of the rectangle's and the triangle's corners on `axis` (a unit vector)
// overlap, within the tolerance.
bool overlap_on(const Eigen::Vector2d& axis, const std::array<Eigen::Vector2d, 4>& rectangle,
                const std::array<Eigen::Vector2d, 3>& triangle) {
  double r_lo = rectangle[0].dot(axis), r_hi = r_lo;
  for (const auto& c : rectangle) r_lo = std::min(r_lo, c.dot(axis)), r_hi = std::max(r_hi, c.dot(axis));
  double t_lo = triangle[0].dot(axis), t_hi = t_lo;
  for (const auto& c : triangle) t_lo = std::min(t_lo, c.dot(axis)), t_hi = std::max(t_hi, c.dot(axis));
  return t_lo <= r_hi + kCandidateEdgeTolerance && r_lo <= t_hi + kCandidateEdgeTolerance;
}

}  // namespace

bool candidate_in_rectangle(const Robot& robot, const CableSet& set, const Eigen::Vector2d& lo,
                            const Eigen::Vector2d& hi) {
  if (robot.cable_count() == 3) return true;
  // Two convex polygons meet unless an edge normal of one of them separates them.
  const std::array<Eigen::Vector2d, 4> rectangle = {lo, {hi.x(), lo.y()}, hi, {lo.x(), hi.y()}};
  std::array<Eigen::Vector2d, 3> triangle;
  for (int k = 0; k < 3; ++k) triangle[k] = robot.pulleys[set[k]].head<2>();
  if (!overlap_on({1.0, 0.0}, rectangle, triangle) || !overlap_on({0.0, 1.0}, rectangle, triangle)) return false;
  for (int k = 0; k < 3; ++k) {
    const Eigen::Vector2d edge = triangle[(k + 1) % 3] - triangle[k];
    if (!overlap_on(Eigen::Vector2d(-edge.y(), edge.x()).normalized(), rectangle, triangle)) return false;
  }
  return true;
}

std::string set_label(const CableSet& set) {
  std::string label = "A";
  for (int i : set) label += std::to_string(i + 1);
  return label;
}

}  // namespace cdpr::core
