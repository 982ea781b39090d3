#pragma once
// What the volume study writes: summary.json, rv_curve.dat, volume.csv (optional), the
// figures rv_curve and volume_<lim>; for a rigid platform also rv_orientation_curve.

#include <nlohmann/json.hpp>
#include <string>

#include "studies/volume/volume_study.hpp"

namespace cdpr::studies {

/// "0.05": the key of a limit in summaries.
std::string limit_key(double limit);

/// summary.json: V_T, V_T_counted, cell, cells, points, statuses, feasible_volume, R_V and
/// V_L and V_L_z_range keyed by limit, R_V_curve, convergence; orientation_V_L, orientation_R_V
/// (when asked for) and orientation_R_V_curve on a rigid platform.
nlohmann::json volume_summary_json(const VolumeSummary& summary);

/// Writes `summary` as summary.json, volume.csv (when write_csv) and the figures; logs a line.
void write_volume(const StudyContext& ctx, const VolumeResult& result, const nlohmann::json& summary,
                  bool write_csv);

}  // namespace cdpr::studies
