#pragma once
// `cdpr study compensation` (docs/compensation.md): on CDPR4 with the optimal pulleys SR* and
// DR* (Table 3) and the corners of Table 2's field, and on CoGiRo (rigid platform, eight
// cables) with SR, DR, no pulleys and each joint's best pulley, the global index of the
// paper's standard controller, of a controller compensating with the exact model, with a
// correction table, and with E unknown in the paper's band (§5.1, 102.2 +- 35 GPa; CoGiRo:
// the same relative band about its 110 GPa): which pulley is best once the controller
// compensates.

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "core/workspace/workspace.hpp"
#include "studies/compensation/compensated_errors.hpp"
#include "studies/study_context.hpp"

namespace cdpr::paper {

struct CompensationSettings {
  std::size_t points = 4096;   ///< grid nodes of every index over RW_C
  double table_spacing = 0.1;  ///< m, the correction table's
  std::size_t truth_samples = 16;  ///< E draws of the band (Latin hypercube), and of a calibration's uncertainty
  std::size_t calibration_candidates = 1000;  ///< Sobol' candidates of the designed calibration
};

struct CompensationCase {
  std::string label;
  core::PulleyDesign pulley;
  double standard = 0.0;         ///< the paper's index, m
  std::size_t standard_infeasible = 0;
  double standard_orientation = 0.0;  ///< rad (rigid platforms)
  studies::CompensatedErrors exact, table, band, e_min, e_max;
  /// The controller's model calibrated by 30 D-optimal poses at 0.1 mm (pulley points, length
  /// offsets, E per cable), the robot drawn from the design's predicted covariance.
  studies::CompensatedErrors calibrated;
  double table_spacing = 0.0;    ///< the table's actual spacing (largest axis), m
};

/// One robot's cases over one region.
struct CompensationRobot {
  std::string robot;             ///< "CDPR4", "CoGiRo"
  core::AxisBox region;          ///< RW_C (CDPR4) or the common feasible box (CoGiRo)
  double e_model = 0.0, e_min = 0.0, e_max = 0.0;  ///< Pa
  bool strict = true;            ///< the model's --strict (CoGiRo: off, as `cdpr study cogiro`)
  std::vector<CompensationCase> cases;
  std::size_t best_under_band = 0;  ///< the case of smallest index under the E band
};

struct CompensationStudyResult {
  CompensationRobot cdpr4;   ///< SR*, DR*, then Table 2's tests 1-8
  CompensationRobot cogiro;  ///< SR, DR (h = 100, r_p = 66.5 mm), none, best SR, best DR
};

/// @throws std::invalid_argument for a bad setting, before any work.
void validate(const studies::StudyContext& ctx, const CompensationSettings& settings);

CompensationStudyResult run_compensation_study(const studies::StudyContext& ctx, const CompensationSettings& settings);

nlohmann::json compensation_summary_json(const CompensationStudyResult& result);
std::string compensation_report_markdown(const CompensationStudyResult& result);
/// indices_<robot>.dat/.gp/.png: every case's indices on a log scale.
void write_compensation_figures(const std::string& dir, const CompensationStudyResult& result);

}  // namespace cdpr::paper
