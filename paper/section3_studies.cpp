#include "paper/section3_studies.hpp"

#include <fmt/format.h>

#include <cmath>

#include "paper/comparison.hpp"
#include "paper/paper_values.hpp"
#include "studies/path/path_output.hpp"
#include "studies/plane/plane_output.hpp"
#include "studies/volume/volume_output.hpp"

namespace cdpr::paper {

using studies::StudyContext;

studies::PathSettings path_settings(const core::Robot& robot, double spacing) {
  const auto endpoints = table().path(robot.name);
  if (!endpoints) throw std::invalid_argument(fmt::format("robot \"{}\" has no path in the paper", robot.name));
  return {endpoints->first, endpoints->second, spacing};
}

nlohmann::json path_json(const core::Robot& robot, const studies::PathSummary& s) {
  nlohmann::json summary = studies::path_summary_json(s);
  const auto endpoints = table().path(robot.name);
  if (endpoints && s.from == endpoints->first && s.to == endpoints->second) {
    summary["paper"]["path_length"] = beside_paper(s.path_length, *table().path_length(robot.name), "paper §3.3.1");
  }
  return summary;
}

nlohmann::json plane_json(const core::Robot& robot, const studies::PlaneSummary& s) {
  nlohmann::json summary = studies::plane_summary_json(s);
  const auto fig12 = table().fig12(robot.name, robot.pulley.joint);
  if (fig12 && std::abs(s.z - table().plane_z) < 1e-12 && s.min_error) {
    summary["paper"]["centre_error"] = beside_paper(*s.centre_error, fig12->centre, "paper Fig. 12");
    const bool is_max = fig12->extreme_is_maximum;
    summary["paper"][is_max ? "max_error" : "min_error"] =
        beside_paper(is_max ? *s.max_error : *s.min_error, fig12->extreme, "paper Fig. 12");
  }
  return summary;
}

nlohmann::json volume_json(const core::Robot& robot, const studies::VolumeSummary& s) {
  nlohmann::json summary = studies::volume_summary_json(s);
  for (const studies::LimitedVolume& v : s.limits) {
    if (const auto paper = table().fig13_rv(robot.name, robot.pulley.joint, v.limit)) {
      summary["paper"]["R_V"][studies::limit_key(v.limit)] = beside_paper(v.R_V, *paper, "paper Fig. 13");
    }
  }
  return summary;
}

studies::PathSummary run_path(const StudyContext& ctx, const studies::PathSettings& settings) {
  const studies::PathResult result = studies::compute_path(ctx, settings);
  studies::write_path(ctx, result, path_json(ctx.robot, result.summary));
  return result.summary;
}

studies::PlaneSummary run_plane(const StudyContext& ctx, const studies::PlaneSettings& settings) {
  const studies::PlaneResult result = studies::compute_plane(ctx, settings);
  studies::write_plane(ctx, result, plane_json(ctx.robot, result.summary));
  return result.summary;
}

studies::VolumeSummary run_volume(const StudyContext& ctx, const studies::VolumeSettings& settings) {
  const studies::VolumeResult result = studies::compute_volume(ctx, settings);
  studies::write_volume(ctx, result, volume_json(ctx.robot, result.summary), settings.write_csv);
  return result.summary;
}

}  // namespace cdpr::paper
