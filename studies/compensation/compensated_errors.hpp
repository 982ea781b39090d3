#pragma once
// The pose error of a compensating controller when the robot is not its model: the controller
// computes the compensated command at each desired pose with `model`; each truth robot
// executes it. The error left is what compensation cannot remove (a wrong E, a calibration's
// uncertainty).

#include <ostream>
#include <string>
#include <vector>

#include "core/three_cable/point_evaluation.hpp"
#include "engine/engine_options.hpp"

namespace cdpr::studies {

struct CompensatedErrors {
  double mean_error = 0.0;              ///< over the feasible (truth, pose) pairs, m; NaN when none
  double mean_orientation_error = 0.0;  ///< rad (rigid platforms)
  double max_error = 0.0;               ///< m
  std::size_t pairs = 0;                ///< truths x poses
  /// Pairs with no command at the pose (nothing holds the platform in the model) or whose
  /// equilibrium in the truth is not feasible: counted, never averaged.
  std::size_t failures = 0;
};

/// Commands in parallel (engine), then every (truth, pose) pair; the sums run in a fixed order.
CompensatedErrors compensated_errors(const core::Robot& model, const std::vector<core::Robot>& truths,
                                     const std::vector<core::Vec3>& poses, const core::EvaluationOptions& options,
                                     const engine::EngineOptions& engine);

/// "WHAT: F of N (truth, pose) pairs without a feasible compensated equilibrium" on `log`
/// (when not null) when there are failures.
void log_failures(std::ostream* log, const std::string& what, const CompensatedErrors& e);

}  // namespace cdpr::studies
