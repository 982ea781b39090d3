#pragma once
// The §3 studies of one robot with the paper's defaults and its numbers beside ours: the
// path of §3.3 (Fig. 10-11), the plane of Fig. 12, the volumes of Fig. 13.

#include <nlohmann/json.hpp>
#include <optional>

#include "studies/path/path_study.hpp"
#include "studies/plane/plane_study.hpp"
#include "studies/volume/volume_study.hpp"

namespace cdpr::paper {

/// The paper's path of the robot (§3.3).
/// @throws std::invalid_argument when the robot is not one of the paper's presets.
studies::PathSettings path_settings(const core::Robot& robot, double spacing);

/// A study's summary.json with a "paper" entry where the paper reports the same quantity:
/// the length of the paper's path, Fig. 12 at z = 2.5 m, Fig. 13's R_V at 0.05 and 0.15 m.
nlohmann::json path_json(const core::Robot& robot, const studies::PathSummary& summary);
nlohmann::json plane_json(const core::Robot& robot, const studies::PlaneSummary& summary);
nlohmann::json volume_json(const core::Robot& robot, const studies::VolumeSummary& summary);

/// Runs and writes each study in ctx.out_dir, with the summaries above.
studies::PathSummary run_path(const studies::StudyContext& ctx, const studies::PathSettings& settings);
studies::PlaneSummary run_plane(const studies::StudyContext& ctx, const studies::PlaneSettings& settings);
studies::VolumeSummary run_volume(const studies::StudyContext& ctx, const studies::VolumeSettings& settings);

}  // namespace cdpr::paper
