#pragma once
// The paper's three-cable model against every cable in the elastic equilibrium (MODEL.md §8)
// on CDPR4: the Fig. 12 plane, R_V(0.05) and R_V(0.15), the global index over RW_C, and how
// many cables are taut, for SR and DR pulleys (Table 1) and SR*, DR* (Table 3).

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "studies/index/global_index.hpp"
#include "studies/study_context.hpp"

namespace cdpr::paper {

struct RedundancySettings {
  int plane_n = 61;                  ///< nodes per side of the Fig. 12 plane
  double cell = 0.1;                 ///< m, R_V cells
  studies::IndexSettings index{studies::IndexRule::kGrid, 8000};  ///< grid: the all-cable model has no sets
};

/// What one model gives on one robot.
struct ModelOutcome {
  double centre_error = 0.0, mean_plane_error = 0.0, max_plane_error = 0.0;  ///< m, the plane
  double rv_005 = 0.0, rv_015 = 0.0;
  double index = 0.0;  ///< m, over RW_C
  std::vector<std::size_t> taut;  ///< all cables: feasible plane nodes by taut cable count (index = count)
  core::GridSpec plane;           ///< the plane's grid
  std::vector<int> taut_map;      ///< all cables: taut cables of each plane node, -1 where infeasible
};

struct RedundancyCase {
  std::string label;
  core::PulleyDesign pulley;
  ModelOutcome best3, all;
};

struct RedundancyResult {
  core::AxisBox rw_c;
  double plane_z = 0.0;
  std::vector<RedundancyCase> cases;
};

/// @throws std::invalid_argument for a bad setting, before any work.
void validate(const studies::StudyContext& ctx, const RedundancySettings& settings);

RedundancyResult run_redundancy(const studies::StudyContext& ctx, const RedundancySettings& settings);

nlohmann::json redundancy_summary_json(const RedundancyResult& result);
std::string redundancy_report_markdown(const RedundancyResult& result);
/// The map of taut cables over the plane of each robot (taut_<n>.dat, .gp, .png) into dir.
void write_redundancy_figures(const std::string& dir, const RedundancyResult& result);

}  // namespace cdpr::paper
