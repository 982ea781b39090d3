#pragma once
// §3.3.1, Fig. 10-11: the pose error along a straight path, up to where the path leaves the
// feasible workspace.

#include <nlohmann/json.hpp>
#include <optional>

#include "studies/study_context.hpp"

namespace cdpr::studies {

struct PathSettings {
  std::optional<core::Vec3> from, to;  ///< default: the paper's path for cdpr3 / cdpr4
  double spacing = 0.01;               ///< m, at most
};

/// The paper's path of a preset (§3.3), or nothing for another robot.
std::optional<std::pair<core::Vec3, core::Vec3>> paper_path(const std::string& robot);

/// Points every `spacing` m at most from `from` to `to` (both included), and their arc lengths.
/// @throws std::invalid_argument for spacing <= 0 or from == to.
std::vector<core::Vec3> segment_points(const core::Vec3& from, const core::Vec3& to,
                                       double spacing, std::vector<double>* arc_lengths);

/// Where the path stays feasible: from the first feasible point to the last point of the
/// unbroken feasible run that follows it.
struct ReachedPart {
  std::size_t first = 0, last = 0;  ///< indices; valid only when `any`
  bool any = false;
};
ReachedPart reached_part(const std::vector<PointRecord>& records);

/// Runs the study in ctx.out_dir: path.csv, summary.json, path_error.gp/.png.
/// summary.json: reached_length, min_error, max_error, path_length, points, statuses, paper.
nlohmann::json run_path_study(const StudyContext& ctx, const PathSettings& settings);

}  // namespace cdpr::studies
