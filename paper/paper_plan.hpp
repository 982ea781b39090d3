#pragma once
// The paper's full-factorial plan (§4.1-4.2, Table 2) on CDPR4: factors joint J (SR/DR),
// lever arm h and radius r_p at the Table 2 levels; and the points of its global index.

#include <functional>
#include <string>
#include <vector>

#include "studies/experiment/robot_experiment.hpp"

namespace cdpr::paper {

/// `preset` with what the command line set on `base`: the cable, the mass and gravity, and the
/// winches' exit height (with the workspace floor kept). Not validated.
core::Robot with_base_settings(core::Robot preset, const core::Robot& base);

/// CDPR4 with the settings of `base` (with_base_settings) and the given pulley: the robot of
/// every configuration of §4-5. @throws std::invalid_argument for an invalid pulley.
core::Robot paper_cdpr4(const core::Robot& base, const core::PulleyDesign& pulley);

/// RW_C of the paper study's full run (docs/paper_report.md): one box for every robot and
/// model of the studies beyond the paper (redundancy, compensation), so that indices compare.
core::AxisBox full_run_rw_c();

/// The robot a plan's run builds from its pulley design (every cable's).
using RobotOfPulley = std::function<core::Robot(const core::PulleyDesign& pulley)>;

/// The 2^3 plan (J varying fastest in standard order, Table 2's levels) on the robots `robot`
/// builds; runs are named "test <Table 2 number>".
studies::RobotExperiment paper_experiment_on(RobotOfPulley robot);

/// The plan on CDPR4 with the cable, mass and gravity of `base` (Table 1 by default).
studies::RobotExperiment paper_experiment(const core::Robot& base);

/// Table 2's test number of a run (1..8: r_p varies fastest, then h, then J), from the
/// run's levels in the plan.
int paper_test_number(const doe::FactorialPlan& plan, std::size_t run);

/// The labels of the plan's effects ("J", "h", "J:h", ...), in Yates order.
std::vector<std::string> plan_effect_labels();

/// The first Table 2 test with pulleys of `joint` (its four tests are the field's corners).
/// @throws std::invalid_argument for a joint that is not a level of the plan.
int first_test_of(core::Joint joint);

/// The box of the global index of §4.3-5: the RW_C of the paper's plan, with RW_max searched
/// as `rw_max` says.
core::AxisBox plan_rw_c(const studies::StudyContext& ctx, const studies::WorkspaceSettings& rw_max);

}  // namespace cdpr::paper
