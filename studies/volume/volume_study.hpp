#pragma once
// Error-limited volumes V_L(lim) and R_V = V_L / V_T over the frame's grid of cells (paper
// §3.3.3, Fig. 13-14): by the adaptive rule (studies/volume/adaptive_field.hpp) or by counting
// every cell, with a convergence check on a column at half the spacing.

#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "core/workspace/workspace.hpp"
#include "studies/evaluation/error_measure.hpp"
#include "studies/evaluation/status_counts.hpp"
#include "studies/study_context.hpp"
#include "studies/volume/adaptive_field.hpp"
#include "studies/volume/volume_rule.hpp"

namespace cdpr::studies {

struct VolumeSettings {
  std::vector<double> limits;  ///< m, at least one
  std::vector<double> orientation_limits;  ///< rad: V_L of the orientation error too (rigid platforms)
  double spacing = 0.05;                   ///< m, cell side at most
  bool convergence_check = true;
  double curve_max = 0.3;    ///< R_V(lim) for lim in [0, curve_max]
  double curve_step = 0.005;
  /// Rigid platforms: R_V(lim) of the orientation error for lim in [0, max], rad.
  double orientation_curve_max = 0.05;
  double orientation_curve_step = 0.0005;
  bool write_csv = true;  ///< volume.csv, one row per solved cell (every cell by counting: about 100 MB at 5 cm cells)
  VolumeRule rule = VolumeRule::kAdaptive;
  int coarse_level = 3;  ///< adaptive rule: the first blocks are 2^level cells a side
  /// Adaptive rule: the largest spread of the corners' errors in a filled block, m and rad.
  double spread = 0.01;
  double orientation_spread = 0.001;
};

/// The stage key of a volume: every setting that changes its summary.
std::string volume_key(const VolumeSettings& settings);

/// The adaptive rule of these settings: their limits, level and spreads.
AdaptiveRule adaptive_rule(const VolumeSettings& settings);

/// Cell centres filling the box [lo, hi] with cells of side at most `spacing` (every side
/// divides the box evenly); `cell_volume` receives the volume of one cell.
/// @throws std::invalid_argument for spacing <= 0 or an empty box.
core::GridSpec cell_grid(const core::Vec3& lo, const core::Vec3& hi, double spacing,
                         double* cell_volume);

/// V_L at one limit.
struct LimitedVolume {
  double limit = 0.0, V_L = 0.0, R_V = 0.0;
  std::optional<std::pair<double, double>> z_range;  ///< lowest and highest cell centre in V_L
};

/// The column counted at the study spacing and at half of it.
struct VolumeConvergence {
  core::Vec3 box_min = core::Vec3::Zero(), box_max = core::Vec3::Zero();
  std::vector<std::pair<double, double>> fractions;  ///< per limit: (spacing, half spacing)
};

/// How the volume was found: the rule, the cells solved, and the adaptive rule's own estimate.
struct VolumeRuleReport {
  VolumeRule rule = VolumeRule::kCount;
  std::size_t solved = 0;  ///< cells solved (every cell when counting)
  std::optional<AdaptiveCheck> check;  ///< adaptive rule only
};

struct VolumeSummary {
  std::string configuration;
  double V_T = 0.0, V_T_counted = 0.0, feasible_volume = 0.0;
  core::Vec3 cell = core::Vec3::Zero();
  std::array<int, 3> cells{};
  StatusCounts counts;
  std::vector<LimitedVolume> limits;
  std::vector<LimitedVolume> orientation_limits;  ///< limit in rad
  std::vector<std::pair<double, double>> curve;  ///< (limit, R_V)
  std::vector<std::pair<double, double>> orientation_curve;  ///< (limit in rad, R_V): rigid platforms only
  std::optional<VolumeConvergence> convergence;
  VolumeRuleReport rule;
};

struct VolumeResult {
  VolumeSummary summary;
  CellField field;  ///< the frame's grid
};

/// @throws std::invalid_argument for a bad limit, spacing or curve, or a grid too large.
void validate(const StudyContext& ctx, const VolumeSettings& settings);

/// Evaluates the frame's cells (checkpointed as "volume", by level for the adaptive rule) and
/// the convergence column.
VolumeResult compute_volume(const StudyContext& ctx, const VolumeSettings& settings);

}  // namespace cdpr::studies
