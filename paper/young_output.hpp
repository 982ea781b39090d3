#pragma once
// What `cdpr study young` writes: summary.json, the index and path data, the figures
// fig18, fig19_sr and fig19_dr.

#include <nlohmann/json.hpp>

#include "paper/young_study.hpp"

namespace cdpr::paper {

/// rw_c, index_points, E, and per pulley (sr, dr): h, r_p, nominal, minus, plus, min, max,
/// relative_width, crossings, per_E, excluded points, the paper's Fig. 18 and §5.2 beside.
nlohmann::json young_summary_json(const YoungResult& result);

/// Writes `summary` as summary.json, the data and the figures into ctx.out_dir; logs a line per pulley.
void write_young(const studies::StudyContext& ctx, const YoungResult& result, const YoungSettings& settings,
                 const nlohmann::json& summary);

}  // namespace cdpr::paper
