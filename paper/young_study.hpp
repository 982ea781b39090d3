#pragma once
// §5, Fig. 18-19: sensitivity of the optimal pulleys SR* and DR* to the cable's Young's
// modulus: the global index over E in [67.2, 137.2] GPa with its band around 102.2 GPa,
// and the error along (-2.32,0,0)->(2.32,0,3.75) for E_min, E_nominal and E_max.

#include <string>
#include <vector>

#include "core/workspace/largest_box.hpp"
#include "paper/paper_values.hpp"
#include "sensitivity/crossings.hpp"
#include "sensitivity/sweep.hpp"
#include "sensitivity/uncertainty_band.hpp"
#include "studies/workspace/workspace_study.hpp"
#include "studies/evaluation/status_counts.hpp"
#include "studies/index/index_settings.hpp"
#include "studies/study_context.hpp"

namespace cdpr::paper {

struct YoungSettings {
  studies::IndexSettings index;  ///< of every global index (a grid of N = 250000 by default)
  studies::WorkspaceSettings rw_max;  ///< for the RW_C of the plan
  double e_min = table().e_min, e_max = table().e_max, e_nominal = table().e_nominal;  ///< Pa, §5.1
  int n_e = 15;  ///< values of E, evenly spaced (15 puts one on the nominal)
  core::PulleyDesign sr = table().optimal_pulley(core::Joint::kSR);  ///< SR*, Table 3 by default
  core::PulleyDesign dr = table().optimal_pulley(core::Joint::kDR);  ///< DR*, Table 3 by default
  core::Vec3 path_from = table().young_path_from, path_to = table().young_path_to;  ///< §5.2
  double path_spacing = 0.01;
};

/// The global index at one E.
struct IndexAtE {
  double E = 0.0, index = 0.0;
  double error = 0.0;  ///< m, the rule's estimate
  std::size_t solves = 0;
  std::size_t averaged = 0, excluded = 0;  ///< nodes
  studies::StatusCounts counts;
};

struct PulleyYoung {
  core::PulleyDesign pulley;
  std::vector<IndexAtE> per_e;
  sensitivity::Sweep1D sweep;
  sensitivity::UncertaintyBand band;
  std::vector<double> s;                  ///< arc length along the path, m
  std::vector<Eigen::VectorXd> curves;    ///< error along the path at E_min, E_nominal, E_max (NaN: infeasible)
  sensitivity::Crossings crossings;       ///< of the E_min and E_max curves
  std::size_t excluded_at_some_e = 0;     ///< RW_C nodes infeasible for at least one E
  std::size_t excluded_at_worst_e = 0;
};

struct YoungResult {
  core::AxisBox rw_c;
  studies::IndexSettings index;
  bool every_cable = false;  ///< the equilibrium holds every cable (index_settings_json)
  std::vector<double> e_values;
  std::vector<PulleyYoung> pulleys;  ///< SR*, DR*
  const PulleyYoung& of(core::Joint joint) const;
};

/// @throws std::invalid_argument for an E range that is not positive, increasing and around
///         the nominal, n_e < 2, or bad index settings.
void validate(const studies::StudyContext& ctx, const YoungSettings& settings);

YoungResult run_young(const studies::StudyContext& ctx, const YoungSettings& settings);

}  // namespace cdpr::paper
