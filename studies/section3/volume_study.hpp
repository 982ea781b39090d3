#pragma once
// §3.3.3, Fig. 13-14: error-limited volumes V_L(lim) and R_V = V_L / V_T, by counting grid
// cells, with a convergence check on a sub-box at half the spacing.

#include <nlohmann/json.hpp>
#include <vector>

#include "core/workspace.hpp"
#include "studies/study_context.hpp"

namespace cdpr::studies {

struct VolumeSettings {
  std::vector<double> limits{0.05, 0.15};  ///< m
  double spacing = 0.05;                   ///< m, cell side at most
  bool convergence_check = true;
  double curve_max = 0.3;    ///< R_V(lim) for lim in [0, curve_max]
  double curve_step = 0.005;
  bool write_csv = true;  ///< volume.csv, one row per cell (about 100 MB at 5 cm cells)
};

/// Cell centres filling the box [lo, hi] with cells of side at most `spacing` (every side
/// divides the box evenly); `cell_volume` receives the volume of one cell.
/// @throws std::invalid_argument for spacing <= 0 or an empty box.
core::GridSpec cell_grid(const core::Vec3& lo, const core::Vec3& hi, double spacing,
                         double* cell_volume);

/// Volume of the cells whose point is feasible with error <= limit (each cell counts once).
double limited_volume(const std::vector<PointRecord>& records, double cell_volume, double limit);

/// Runs the study in ctx.out_dir: summary.json (V_T, R_V keyed by limit, R_V_curve,
/// convergence), volume.csv, figures rv_curve and volume_<lim>.
nlohmann::json run_volume_study(const StudyContext& ctx, const VolumeSettings& settings);

}  // namespace cdpr::studies
