#pragma once
// The pose error and the chosen three-cable set over a horizontal plane (paper §3.3.2,
// Fig. 9 and 12).

#include <map>
#include <optional>
#include <string>
#include <vector>

#include "core/workspace/workspace.hpp"
#include "studies/evaluation/orientation_errors.hpp"
#include "studies/evaluation/status_counts.hpp"
#include "studies/study_context.hpp"

namespace cdpr::studies {

struct PlaneSettings {
  std::optional<double> z;  ///< m; none: mid-height of the frame
  int n = 101;              ///< nodes per side over the frame's top-view bounding box (>= 2)
};

/// Distance in top view from a node to the nearest pulley below which it counts as "towards
/// the corners", m.
constexpr double kCornerRadius = 0.75;

/// Distance in top view from `xy` to the nearest pulley, m.
double distance_to_nearest_pulley(const core::Robot& robot, const Eigen::Vector2d& xy);

/// The grid of the study. @throws std::invalid_argument when z is outside the frame, n < 2
/// or n^2 points exceed the memory budget.
core::GridSpec plane_grid(const StudyContext& ctx, const PlaneSettings& settings);

struct PlaneSummary {
  std::string configuration;
  double z = 0.0;
  core::GridSpec grid;
  StatusCounts counts;
  /// Over the feasible nodes; absent when none is feasible.
  std::optional<double> min_error, max_error, centre_error;
  Eigen::Vector2d min_at = Eigen::Vector2d::Zero(), max_at = Eigen::Vector2d::Zero();
  /// Mean error within kCornerRadius of a pulley's top view; absent when no node is there.
  std::optional<double> corner_error;
  std::optional<OrientationErrors> orientation;  ///< a rigid platform's, over the feasible nodes
  std::map<std::string, std::size_t> chosen_sets;  ///< feasible nodes by chosen set
  /// Error of every node in grid order, NaN where infeasible (for node-by-node comparisons).
  std::vector<double> node_errors;
};

struct PlaneResult {
  PlaneSummary summary;
  std::vector<PointRecord> records;  ///< grid order
};

/// Evaluates the plane (checkpointed as "plane").
PlaneResult compute_plane(const StudyContext& ctx, const PlaneSettings& settings);

}  // namespace cdpr::studies
