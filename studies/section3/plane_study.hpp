#pragma once
// §3.3.2, Fig. 9 and 12: the pose error and the chosen three-cable set over a horizontal plane.

#include <nlohmann/json.hpp>

#include "core/workspace.hpp"
#include "studies/study_context.hpp"

namespace cdpr::studies {

struct PlaneSettings {
  double z = 2.5;  ///< m
  int n = 101;     ///< nodes per side over the frame's top-view bounding box (>= 2)
};

/// The grid of the study (validated: z inside the frame, n >= 2).
core::GridSpec plane_grid(const core::Robot& robot, const PlaneSettings& settings);

/// Runs the study in ctx.out_dir: plane.csv, plane_grid.dat, summary.json, figures
/// plane_error (map with iso-contours) and plane_sets (chosen set).
/// summary.json: min_error, min_at, max_error, max_at, feasible_points, grid, centre_error,
/// corner_error (mean within 0.75 m of a pulley's top view), statuses, paper.
nlohmann::json run_plane_study(const StudyContext& ctx, const PlaneSettings& settings);

}  // namespace cdpr::studies
