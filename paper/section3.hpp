#pragma once
// §3 of the paper in one run: path, plane and volume studies for CDPR3 and CDPR4 with SR and
// DR pulleys, and the node-by-node comparison of the DR and SR planes.

#include <string>
#include <vector>

#include "paper/paper_values.hpp"
#include "studies/path/path_study.hpp"
#include "studies/plane/plane_study.hpp"
#include "studies/volume/volume_study.hpp"

namespace cdpr::paper {

/// The volume study at Fig. 13's limits.
studies::VolumeSettings fig13_volume_settings();

struct Section3Settings {
  double path_spacing = 0.01;  ///< m
  studies::PlaneSettings plane{table().plane_z};  ///< Fig. 12's plane
  studies::VolumeSettings volume = fig13_volume_settings();
  bool write = true;  ///< false: compute only (no CSV, summaries or figures of the sub-studies)
};

struct Section3Configuration {
  core::Robot robot;
  std::string name;  ///< "cdpr4_sr"
  studies::PathSummary path;
  studies::PlaneSummary plane;
  studies::VolumeSummary volume;
};

/// The DR and SR planes of one preset, node by node on the same grid.
struct PlaneComparison {
  std::string preset;
  std::size_t both_feasible = 0;  ///< nodes feasible with both joints
  std::size_t dr_above = 0;       ///< of those, nodes where DR's error exceeds SR's
  double farthest_dr_above = 0.0; ///< m from the origin, the farthest of them
};

struct Section3Result {
  std::vector<Section3Configuration> configurations;  ///< cdpr3_sr, cdpr3_dr, cdpr4_sr, cdpr4_dr
  std::vector<PlaneComparison> plane_comparisons;     ///< cdpr3, cdpr4
  /// The configuration of a preset and joint, or null.
  const Section3Configuration* find(const std::string& preset, core::Joint joint) const;
};

/// The four robots: the presets with `base`'s pulley dimensions, cable, mass and gravity
/// (Table 1 by default), each with SR and DR pulleys.
std::vector<core::Robot> section3_robots(const core::Robot& base);

/// @throws std::invalid_argument for a bad setting (checked on every robot), before any work.
void validate(const studies::StudyContext& base, const Section3Settings& settings);

/// Runs (and writes) the sub-studies in base.out_dir/<configuration>/{path,plane,volume};
/// each is a stage, so that a resumed run skips the finished ones.
Section3Result run_section3(const studies::StudyContext& base, const Section3Settings& settings);

}  // namespace cdpr::paper
