#pragma once
// What `cdpr study optimum` writes: summary.json (lines, optima, every evaluation), the map,
// locus and line data and the figures fig17_sr, fig17_dr.

#include <nlohmann/json.hpp>

#include "paper/optimum_study.hpp"

namespace cdpr::paper {

/// rw_c, index_points, field, and per joint: lines, optima (with the paper's Table 3),
/// evaluations, evaluated, excluded_points.
nlohmann::json optimum_summary_json(const OptimumResult& result);

/// Writes `summary` as summary.json, the data and the figures into ctx.out_dir; logs a line per joint.
void write_optimum(const studies::StudyContext& ctx, const OptimumResult& result, const OptimumSettings& settings,
                   const nlohmann::json& summary);

}  // namespace cdpr::paper
