#pragma once
// §4.1-4.2, Table 2, Fig. 15-16: the paper's full-factorial plan on CDPR4, factors joint
// J (SR/DR), lever arm h (100/150 mm) and radius r_p (35/98 mm).

#include <nlohmann/json.hpp>

#include "studies/experiments/robot_experiment.hpp"

namespace cdpr::studies {

/// CDPR4 with the cable, mass and gravity of `base` and the given pulley: the robot of
/// every configuration of §4-5.
core::Robot paper_cdpr4(const core::Robot& base, const core::PulleyDesign& pulley);

/// The points of the global index of §4.3-5: a grid of N points in the RW_C of the paper's
/// plan (RW_max searched on a grid of spacing `rw_spacing`), and its key for the stage cache.
struct PlanIndexPoints {
  core::AxisBox rw_c;
  std::vector<core::Vec3> points;
  std::string key;
};
PlanIndexPoints plan_index_points(const StudyContext& ctx, double rw_spacing, std::size_t points);

/// The 2^3 plan (factors J, h, r_p, J varying fastest in standard order) on CDPR4 with the
/// cable, mass and gravity of `base` (Table 1 by default).
RobotExperiment paper_experiment(const core::Robot& base);

/// Table 2's test number (1..8, r_p varying fastest) of a standard-order run (J fastest).
int paper_test_number(std::size_t standard_run);

/// Runs the study in ctx.out_dir: summary.json (runs by test: test, joint, h, r_p, index,
/// rw_max; rw_c; effects keyed J, h, r_p, J:h, J:r_p, h:r_p, J:h:r_p; checks; paper),
/// fig15_responses and fig16_effects.
nlohmann::json run_paper_doe_study(const StudyContext& ctx, const ExperimentSettings& settings);

}  // namespace cdpr::studies
