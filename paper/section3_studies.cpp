#include "paper/section3_studies.hpp"

#include <fmt/format.h>

#include "paper/comparison_output.hpp"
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
  if (const auto length = path_length_beside_paper(robot, s)) summary["paper"]["path_length"] = beside_paper(*length);
  return summary;
}

nlohmann::json plane_json(const core::Robot& robot, const studies::PlaneSummary& s) {
  nlohmann::json summary = studies::plane_summary_json(s);
  const PlaneBesidePaper paper = plane_beside_paper(robot, s);
  if (paper.centre_error) summary["paper"]["centre_error"] = beside_paper(*paper.centre_error);
  if (paper.min_error) summary["paper"]["min_error"] = beside_paper(*paper.min_error);
  if (paper.max_error) summary["paper"]["max_error"] = beside_paper(*paper.max_error);
  return summary;
}

nlohmann::json volume_json(const core::Robot& robot, const studies::VolumeSummary& s) {
  nlohmann::json summary = studies::volume_summary_json(s);
  for (const studies::LimitedVolume& v : s.limits) {
    if (const auto rv = rv_beside_paper(robot, v)) summary["paper"]["R_V"][studies::limit_key(v.limit)] = beside_paper(*rv);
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
