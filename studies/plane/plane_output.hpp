#pragma once
// What the plane study writes: plane.csv, plane_grid.dat, summary.json, the figures
// plane_error (map with iso-contours) and plane_sets (chosen set).

#include <nlohmann/json.hpp>

#include "studies/plane/plane_study.hpp"

namespace cdpr::studies {

/// summary.json: z, grid, points, feasible_points, statuses, min/max error and where,
/// centre_error, corner_error, corner_radius, chosen_sets.
nlohmann::json plane_summary_json(const PlaneSummary& summary);

/// Writes the CSV, `summary` as summary.json, the grid data and figures; logs a line.
void write_plane(const StudyContext& ctx, const PlaneResult& result, const nlohmann::json& summary);

}  // namespace cdpr::studies
