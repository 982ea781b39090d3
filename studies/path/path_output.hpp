#pragma once
// What the path study writes: path.csv (one row per point), summary.json, path_error.gp/.png.

#include <nlohmann/json.hpp>

#include "studies/path/path_study.hpp"

namespace cdpr::studies {

/// summary.json: from, to, path_length, spacing, points, reached_length, reached_from,
/// min/max error and where, statuses.
nlohmann::json path_summary_json(const PathSummary& summary);

/// Writes path.csv, `summary` as summary.json and the figure into ctx.out_dir; logs a line.
void write_path(const StudyContext& ctx, const PathResult& result, const nlohmann::json& summary);

}  // namespace cdpr::studies
