#pragma once
// The generic part of an experiment's summary.json.

#include <nlohmann/json.hpp>

#include "studies/experiment/robot_experiment.hpp"

namespace cdpr::studies {

/// runs (standard order: levels, index, averaged_points, statuses, rw_max), rw_c,
/// index_grid, index_points, effect_definition, grand_mean, effects keyed by label,
/// yates_vs_least_squares_max_difference, lenth; on rigid platforms also orientation_index per
/// run, orientation_grand_mean, orientation_effects and orientation_lenth (rad).
nlohmann::json experiment_json(const RobotExperiment& experiment, const ExperimentResult& result);

}  // namespace cdpr::studies
