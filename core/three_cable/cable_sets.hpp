#pragma once
// Candidate three-cable sets (MODEL.md §5).

#include <cmath>
#include <vector>

#include "core/math/convex_hull.hpp"

#include "core/three_cable/degm_problem.hpp"

namespace cdpr::core {

/// Calls f(set) for every candidate set (see candidate_sets), allocating nothing.
template <typename F>
void for_each_candidate_set(const Robot& robot, const Vec3& p_des, F&& f);

/// For m = 3, the one set {0, 1, 2}. For m >= 4, every triple of cables whose top-view
/// triangle contains the top view of p_des (edges included, within 1e-9 m), in
/// lexicographic order; for CDPR4 these are among A1A2A3, A1A2A4, A1A3A4, A2A3A4.
std::vector<CableSet> candidate_sets(const Robot& robot, const Vec3& p_des);

/// Every set some desired pose may use: {0, 1, 2} for m = 3; for m >= 4 every triple whose
/// top-view triangle has a non-zero area, in lexicographic order.
std::vector<CableSet> all_cable_sets(const Robot& robot);

/// True when `set` is a candidate (for_each_candidate_set) at some point of the top-view
/// rectangle [lo, hi]: for m >= 4, its triangle meets the rectangle (edges included, within
/// the same 1e-9 m); for m = 3, always.
bool candidate_in_rectangle(const Robot& robot, const CableSet& set, const Eigen::Vector2d& lo,
                            const Eigen::Vector2d& hi);

/// "A234"-style label of a set (1-based cable numbers).
std::string set_label(const CableSet& set);

/// How far outside a top-view triangle p_des may lie and still count as inside, m.
constexpr double kCandidateEdgeTolerance = 1e-9;

template <typename F>
void for_each_candidate_set(const Robot& robot, const Vec3& p_des, F&& f) {
  const int m = robot.cable_count();
  if (m == 3) {
    f(CableSet{0, 1, 2});
    return;
  }
  constexpr double kEdgeTolerance = kCandidateEdgeTolerance;
  const Eigen::Vector2d q(p_des.x(), p_des.y());
  auto top = [&](int i) { return Eigen::Vector2d(robot.pulleys[i].x(), robot.pulleys[i].y()); };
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
        if (inside) f(CableSet{i, j, k});
      }
    }
  }
}

}  // namespace cdpr::core
