#pragma once
// What `cdpr study optimum` writes: summary.json (lines, optima, every evaluation), the map,
// locus and line data and the figures fig17_sr, fig17_dr.

#include <nlohmann/json.hpp>

#include "paper/optimum_study.hpp"

namespace cdpr::paper {

/// rw_c, index_points, field, and per joint: lines, optima (with the paper's Table 3),
/// evaluations, evaluated, excluded_points.
nlohmann::json optimum_summary_json(const OptimumResult& result);

/// One map of an optimum study as data and a figure: the index or the orientation index of
/// a joint over (r_p, h), its loci of minima, their fitted lines and the paper's line.
struct OptimumMap {
  std::string robot = "CDPR4";   ///< in the title
  std::string figure;            ///< "fig17_sr"
  std::string stem;              ///< data files map_<stem>.dat, lines_, locus_, locus_per_h_
  core::Joint joint = core::Joint::kSR;
  const sensitivity::Map2D* map = nullptr;
  const MinimaLine* per_r_p = nullptr;
  const MinimaLine* per_h = nullptr;
  /// The slope the title gives first: the locus the optimum search followed (null: per_r_p's).
  const std::optional<sensitivity::OriginLineFit>* followed = nullptr;
  double best_r_p = 0.0, best_h = 0.0;  ///< m, marked "optimum"
  std::string quantity = "global index (mm)";
  std::string caption = " (Fig. 17)";
  std::string cblabel = "mean ||dp|| (mm)";
  std::string value_column = "index_mm";      ///< the map data's third column (values written x 1e3)
  std::string paper_line_title = "paper's line";
};

/// The position index's map of a joint (the paper's Fig. 17 for CDPR4).
OptimumMap position_map(const JointOptimum& joint, const std::string& robot = "CDPR4");

/// Writes the map's data and its figure into `dir`.
void write_optimum_map(const std::string& dir, const OptimumMap& map, const OptimumSettings& settings);

/// Writes `summary` as summary.json, the data and the figures into ctx.out_dir; logs a line per joint.
void write_optimum(const studies::StudyContext& ctx, const OptimumResult& result, const OptimumSettings& settings,
                   const nlohmann::json& summary);

}  // namespace cdpr::paper
