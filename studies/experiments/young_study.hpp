#pragma once
// §5, Fig. 18-19: sensitivity of the optimal pulleys SR* and DR* to the cable's Young's
// modulus: the global index over E in [67.2, 137.2] GPa with its band around 102.2 GPa,
// and the error along (-2.32,0,0)->(2.32,0,3.75) for E_min, E_mean and E_max.

#include <nlohmann/json.hpp>

#include "core/robot.hpp"
#include "studies/experiments/robot_experiment.hpp"

namespace cdpr::studies {

struct YoungSettings {
  std::size_t points = 250000;
  double rw_spacing = 0.05;
  double e_min = 67.2e9, e_max = 137.2e9, e_nominal = 102.2e9;  ///< Pa
  int n_e = 15;  ///< values of E, evenly spaced (15 puts one on the nominal 102.2 GPa)
  core::PulleyDesign sr{core::Joint::kSR, 0.1077, 0.035};  ///< SR* (Table 3 by default)
  core::PulleyDesign dr{core::Joint::kDR, 0.100, 0.080};   ///< DR* (Table 3 by default)
  core::Vec3 path_from{-2.32, 0.0, 0.0}, path_to{2.32, 0.0, 3.75};
  double path_spacing = 0.01;
};

/// Runs the study in ctx.out_dir: summary.json with sr, dr: {nominal, minus, plus,
/// relative_width, crossings, per-E indices and excluded points}; figures fig18, fig19_sr,
/// fig19_dr.
nlohmann::json run_young_study(const StudyContext& ctx, const YoungSettings& settings);

}  // namespace cdpr::studies
