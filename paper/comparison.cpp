#include "paper/comparison.hpp"

#include <fmt/format.h>

#include <cmath>

#include "paper/paper_values.hpp"

namespace cdpr::paper {

double difference_to_paper(double ours, double paper) { return paper != 0.0 ? (ours - paper) / paper : ours - paper; }

std::optional<Comparison> path_length_beside_paper(const core::Robot& robot, const studies::PathSummary& path) {
  const auto endpoints = table().path(robot.name);
  if (!endpoints || path.from != endpoints->first || path.to != endpoints->second) return std::nullopt;
  return Comparison{path.path_length, *table().path_length(robot.name), "paper §3.3.1"};
}

PlaneBesidePaper plane_beside_paper(const core::Robot& robot, const studies::PlaneSummary& plane) {
  PlaneBesidePaper out;
  const auto fig12 = table().fig12(robot.name, robot.pulley.joint);
  if (!fig12 || std::abs(plane.z - table().plane_z) >= 1e-12 || !plane.min_error) return out;
  out.centre_error = Comparison{*plane.centre_error, fig12->centre, "paper Fig. 12"};
  if (fig12->extreme_is_maximum) {
    out.max_error = Comparison{*plane.max_error, fig12->extreme, "paper Fig. 12"};
  } else {
    out.min_error = Comparison{*plane.min_error, fig12->extreme, "paper Fig. 12"};
  }
  return out;
}

std::optional<Comparison> rv_beside_paper(const core::Robot& robot, const studies::LimitedVolume& volume) {
  const auto paper = table().fig13_rv(robot.name, robot.pulley.joint, volume.limit);
  if (!paper) return std::nullopt;
  return Comparison{volume.R_V, *paper, "paper Fig. 13"};
}

DoeBesidePaper doe_beside_paper(const DoeResult& result) {
  const PaperTable& paper = table();
  return {{result.runs.rw_c.volume(), paper.rw_c_volume, "paper §4.2.1"},
          {result.test(1).index, paper.test_1_index, fmt::format("paper Fig. 15 (about {:g} m)", paper.test_1_index)},
          {result.test(7).index, paper.test_7_index, fmt::format("paper Fig. 15 (about {:g} m)", paper.test_7_index)}};
}

LinesBesidePaper lines_beside_paper(const JointOptimum& joint) {
  const Optimum paper = *table().optimum(joint.joint);
  const auto slope = [&](const std::optional<sensitivity::OriginLineFit>& line) -> std::optional<Comparison> {
    if (!line) return std::nullopt;
    return Comparison{line->slope, paper.slope, paper.line_source};
  };
  return {slope(joint.line), slope(joint.per_r_p.line), slope(joint.per_h.line)};
}

OptimumBesidePaper optimum_beside_paper(const JointOptimum& joint) {
  const Optimum paper = *table().optimum(joint.joint);
  const OptimumCandidate& best = joint.best;
  OptimumBesidePaper out{{best.r_p, paper.r_p, "Table 3"}, {best.h, paper.h, "Table 3"}, {best.index, paper.index, "Table 3"},
                         std::nullopt};
  for (const OptimumCandidate& c : joint.candidates) {
    if (c.label == "on_line") out.line_in_field_index = Comparison{c.index, paper.index, "Table 3 (the paper's method)"};
  }
  return out;
}

YoungBesidePaper young_beside_paper(const PulleyYoung& pulley) {
  const YoungBand paper = *table().young_band(pulley.pulley.joint);
  const double sr_width = table().young_band(core::Joint::kSR)->relative_width();
  const double dr_width = table().young_band(core::Joint::kDR)->relative_width();
  const sensitivity::UncertaintyBand& band = pulley.band;
  YoungBesidePaper out{{band.nominal, paper.nominal, "Fig. 18"},
                       {band.minus, paper.minus, "Fig. 18"},
                       {band.plus, paper.plus, "Fig. 18"},
                       {band.relative_width, paper.relative_width(),
                        fmt::format("§5.1 ({:.2f} % SR*, {:.2f} % DR*)", sr_width * 100, dr_width * 100)},
                       std::nullopt};
  if (!pulley.crossings.points.empty()) out.crossing = Comparison{pulley.crossings.points.front().s, paper.crossing, "§5.2"};
  return out;
}

}  // namespace cdpr::paper
