#pragma once
// A designed experiment on robots (paper §4.1): each run of a plan configures a robot; each
// robot's RW_max is found; RW_C is their intersection; the response of a run is the global
// index (eq. 15), the mean pose error over a regular grid of N points in RW_C.

#include <functional>
#include <optional>
#include <string>

#include "doe/effects.hpp"
#include "doe/fractional_plan.hpp"
#include "studies/experiment/global_index.hpp"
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
  std::size_t points = 250000;  ///< N: a grid of ceil(N^(1/3)) nodes per axis in RW_C
  double rw_spacing = 0.05;     ///< m, grid spacing of the RW_max searches
  core::BoxShape rw_shape = core::BoxShape::kFree;  ///< of every RW_max
  WorkspaceSettings rw_max() const { return {rw_spacing, rw_shape}; }
};

struct RunResult {
  core::Robot robot;
  std::optional<core::AxisBox> rw_max;
  double index = 0.0;          ///< mean ||dp|| over the feasible points of the RW_C grid, m
  std::size_t feasible = 0;    ///< points averaged
  StatusCounts counts;         ///< every point, by status (excluded ones say why)
};

struct ExperimentResult {
  std::vector<RunResult> runs;  ///< standard order
  core::AxisBox rw_c;
  std::array<int, 3> index_grid{};
  doe::EffectTable effects;     ///< Yates
  doe::EffectTable least_squares;
};

/// @throws std::invalid_argument for N below kMinIndexPoints, a spacing <= 0 or grids
///         beyond the memory budget (checked on the base robot's frame).
void validate(const StudyContext& ctx, const ExperimentSettings& settings);

/// RW_max of every run and RW_C, their intersection (§4.1.1); fills runs[i].robot and rw_max.
/// @throws std::invalid_argument when a run has no feasible box or RW_C is empty.
void common_workspace(const StudyContext& base, const RobotExperiment& experiment, const WorkspaceSettings& rw_max,
                      ExperimentResult* result);

/// Runs the experiment: RW_max per run, RW_C, the global index per run, the effects.
/// @throws std::invalid_argument when a run has no feasible box or RW_C is empty.
ExperimentResult run_robot_experiment(const StudyContext& base, const RobotExperiment& experiment,
                                      const ExperimentSettings& settings);

}  // namespace cdpr::studies
