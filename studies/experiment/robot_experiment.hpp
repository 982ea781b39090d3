#pragma once
// A designed experiment on robots (paper §4.1): each run of a plan configures a robot; each
// robot's RW_max is found; RW_C is their intersection; the response of a run is the global
// index (eq. 15), the mean pose error over RW_C by the rule the settings name.

#include <functional>
#include <optional>
#include <string>

#include "doe/effects.hpp"
#include "doe/fractional_plan.hpp"
#include "studies/index/global_index.hpp"
#include "studies/study_context.hpp"
#include "studies/workspace/workspace_study.hpp"

namespace cdpr::studies {

/// A plan and how each of its runs (standard order) configures the robot.
struct RobotExperiment {
  doe::FractionalPlan plan;
  std::function<core::Robot(const doe::FactorialPlan& plan, std::size_t run)> configure;
  /// Name of a run in logs and checkpoints (default "run <standard order>").
  std::function<std::string(std::size_t run)> run_name;
};

struct ExperimentSettings {
  IndexSettings index;          ///< the global index over RW_C (grid of N = 250000 by default)
  WorkspaceSettings rw_max;     ///< every RW_max search (grid spacing 0.05 m by default)
};

struct RunResult {
  core::Robot robot;
  std::optional<core::AxisBox> rw_max;
  GlobalIndex index;           ///< over RW_C
};

struct ExperimentResult {
  std::vector<RunResult> runs;  ///< standard order
  core::AxisBox rw_c;
  IndexSettings index_settings;
  bool every_cable = false;     ///< the equilibrium holds every cable (index_settings_json)
  doe::EffectTable effects;     ///< Yates
  doe::EffectTable least_squares;
  /// Of the runs' orientation indices (rad), when every run is a rigid platform (else absent).
  std::optional<doe::EffectTable> orientation_effects, orientation_least_squares;
};

/// @throws std::invalid_argument for invalid index settings, a spacing <= 0 or grids
///         beyond the memory budget (checked on the base robot's frame).
void validate(const StudyContext& ctx, const ExperimentSettings& settings);

/// One line of the log: the index, its estimated error, the rule, its cost and the nodes left out.
void log_index(std::ostream& log, const std::string& run, const StudyContext& ctx, const GlobalIndex& g);

/// RW_max of every run and RW_C, their intersection (§4.1.1); fills runs[i].robot and rw_max.
/// @throws std::invalid_argument when a run has no feasible box or RW_C is empty.
void common_workspace(const StudyContext& base, const RobotExperiment& experiment, const WorkspaceSettings& rw_max,
                      ExperimentResult* result);

/// RW_max of every run from every node of the frame grid, and RW_C as the largest box whose
/// nodes are feasible for every run at once: it contains the intersection of the RW_max and
/// exists whenever a node is feasible for all, where robots whose feasible workspaces have
/// holes (a rigid platform) can have RW_max that do not meet. Fills runs[i].robot and rw_max.
/// @throws std::invalid_argument when a run has no feasible box or no node is feasible for all.
void common_feasible_workspace(const StudyContext& base, const RobotExperiment& experiment,
                               const WorkspaceSettings& rw_max, ExperimentResult* result);

/// The global index of every run over result->rw_c and the effects (the second half of
/// run_robot_experiment). @throws std::invalid_argument when a run has no feasible point.
void run_indices(const StudyContext& base, const RobotExperiment& experiment, const IndexSettings& index,
                 ExperimentResult* result);

/// Runs the experiment: RW_max per run, RW_C, the global index per run, the effects (and those
/// of the orientation index on rigid platforms).
/// @throws std::invalid_argument when a run has no feasible box or RW_C is empty.
ExperimentResult run_robot_experiment(const StudyContext& base, const RobotExperiment& experiment,
                                      const ExperimentSettings& settings);

}  // namespace cdpr::studies
