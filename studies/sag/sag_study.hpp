#pragma once
// Where cable sag matters (docs/sag.md): for CDPR4 with the paper's 4 mm steel cable and for
// CoGiRo with its 6 mm cable, at its size and at 2x and 4x, the same plane of desired poses
// solved with straight cables and with catenaries; how far the weight moves the platform,
// where by more than 1 and 5 mm, and whether DR still beats SR.

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "studies/plane/plane_study.hpp"
#include "studies/study_context.hpp"

namespace cdpr::studies {

/// Mass per metre of the cables, kg/m: steel (7850 kg/m^3) over the nominal cross-section
/// times a fill factor of 0.634 for a stranded rope; 0.0625 kg/m at 4 mm (catalogues of 7x19
/// galvanised steel rope give 0.06 to 0.065 kg/m), 0.141 kg/m at 6 mm. An assumption: neither
/// the paper nor CoGiRo's publication gives it.
double steel_rope_linear_mass(double diameter);

struct SagSettings {
  int n = 41;                                ///< plane nodes per side
  std::vector<double> limits = {1e-3, 5e-3};  ///< m: the displacement thresholds
};

/// One robot's plane, straight against catenary.
struct SagCase {
  std::string label;
  core::Robot robot;
  double plane_z = 0.0;
  core::GridSpec grid;
  std::vector<PointRecord> straight, catenary;  ///< grid order
  std::vector<double> displacement;             ///< |p_catenary - p_straight|, m; NaN unless both feasible
  std::size_t both_feasible = 0;
  std::vector<std::size_t> beyond;  ///< nodes (of both_feasible) moved by more than each limit
  double mean_straight = 0.0, mean_catenary = 0.0;  ///< mean error over the nodes feasible in both, m
  double max_displacement = 0.0, median_displacement = 0.0;
  double max_orientation_change = 0.0;  ///< rigid platforms: largest |orientation error change|, rad
};

struct SagResult {
  SagSettings settings;
  std::vector<SagCase> cases;
};

/// @throws std::invalid_argument for n < 2 or a limit that is not > 0, before any work.
void validate(const SagSettings& settings);

SagResult run_sag(const StudyContext& ctx, const SagSettings& settings);

nlohmann::json sag_summary_json(const SagResult& result);
std::string sag_report_markdown(const SagResult& result);
/// The displacement map of each case (sag_<k>.dat, .gp, .png) and the nodes' CSV (sag_<k>.csv).
void write_sag_outputs(const std::string& dir, const SagResult& result);

}  // namespace cdpr::studies
