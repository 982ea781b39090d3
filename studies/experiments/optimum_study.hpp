#pragma once
// §4.3, Fig. 17, Table 3: the global index over (r_p, h) in the triangle h >= r_p for SR and
// DR pulleys on CDPR4, over the RW_C of the paper's plan; the line through the origin fitted
// to the locus of minima (D_SR, D_DR) and the optimum pulley inside the plan's field.

#include <nlohmann/json.hpp>

#include "core/robot.hpp"
#include "studies/experiments/robot_experiment.hpp"

namespace cdpr::studies {

struct OptimumSettings {
  std::size_t points = 250000;  ///< N of every global index
  double rw_spacing = 0.05;     ///< m, for the RW_C of the plan
  int n_rp = 12, n_h = 12;      ///< map resolution
  double rp_min = 0.005, rp_max = 0.098;  ///< m
  double h_min = 0.005, h_max = 0.150;    ///< m
  bool refine = true;  ///< golden-section search for the optimum along the fitted line in the field
};

/// The plan's field: 100 <= h <= 150 mm, 35 <= r_p <= 98 mm, h >= r_p.
bool in_study_field(double r_p, double h);

/// Runs the study in ctx.out_dir: summary.json with `lines` {sr, dr: {slope}} (h = slope r_p),
/// `optima` {sr, dr: {h, r_p, index}}, the maps, paper values; figures fig17_sr, fig17_dr.
nlohmann::json run_optimum_study(const StudyContext& ctx, const OptimumSettings& settings);

}  // namespace cdpr::studies
