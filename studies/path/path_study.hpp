#pragma once
// The pose error along a straight path (paper §3.3.1, Fig. 10-11), up to where the path
// leaves the feasible workspace.

#include <optional>
#include <string>
#include <vector>

#include "studies/evaluation/orientation_errors.hpp"
#include "studies/evaluation/status_counts.hpp"
#include "studies/study_context.hpp"

namespace cdpr::studies {

struct PathSettings {
  core::Vec3 from = core::Vec3::Zero(), to = core::Vec3::Zero();
  double spacing = 0.01;  ///< m, at most
};

/// Points every `spacing` m at most from `from` to `to` (both included), and their arc lengths.
/// @throws std::invalid_argument for spacing <= 0 or from == to.
std::vector<core::Vec3> segment_points(const core::Vec3& from, const core::Vec3& to,
                                       double spacing, std::vector<double>* arc_lengths);

/// Where the path stays feasible: its longest unbroken feasible run (the first of equal
/// ones). A short gap near a wall (a cable that would push, under --strict) does not hide the
/// run up to the tension limit.
struct ReachedPart {
  std::size_t first = 0, last = 0;  ///< indices; valid only when `any`
  bool any = false;
  std::size_t runs = 0;  ///< unbroken feasible runs along the path
};
ReachedPart reached_part(const std::vector<PointRecord>& records);

/// What the path study found (the stage-cache value of a path).
struct PathSummary {
  std::string configuration;
  core::Vec3 from = core::Vec3::Zero(), to = core::Vec3::Zero();
  double path_length = 0.0, spacing = 0.0;
  std::size_t points = 0;
  double reached_length = 0.0, reached_from = 0.0;  ///< m along the path: the longest feasible run
  std::size_t feasible_runs = 0;                     ///< unbroken feasible runs along the path
  /// Over the reached part; absent when no point is feasible.
  std::optional<double> min_error, min_error_at, max_error, max_error_at;
  std::optional<OrientationErrors> orientation;  ///< a rigid platform's, over the reached part
  StatusCounts counts;
};

struct PathResult {
  PathSummary summary;
  std::vector<double> s;  ///< arc length of each point, m
  std::vector<PointRecord> records;
};

/// @throws std::invalid_argument for a bad spacing, an empty path or one too long for memory.
/// Endpoints outside the frame are allowed (their points are reported outside_frame).
void validate(const StudyContext& ctx, const PathSettings& settings);

/// Evaluates the path (checkpointed as "path").
PathResult compute_path(const StudyContext& ctx, const PathSettings& settings);

}  // namespace cdpr::studies
