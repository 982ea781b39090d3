#pragma once
// Simulated measurements (docs/calibration.md): the pose a "true" robot reaches at each
// desired pose when the controller commands the standard lengths of its nominal model, plus
// seeded Gaussian noise, as a measurement file the calibration reads. For planning a
// campaign before buying tracker time, and for the tests.

#include <cstdint>
#include <string>
#include <vector>

#include "core/three_cable/point_evaluation.hpp"
#include "studies/calibration/measurement_file.hpp"

namespace cdpr::studies {


struct SimulatedCampaign {
  std::vector<Measurement> measurements;
  /// Desired poses the truth cannot hold with the command (row, status): not measured.
  std::vector<std::pair<std::size_t, core::SetStatus>> skipped;
};

/// The truth's equilibrium for the nominal's standard command at each pose: the best-three
/// model's feasible set of smallest error, or every cable (--cables all, rigid platforms at
/// options.model.orientation); Gaussian noise from `seed`, the same draws whatever else
/// changes (keyed by row and coordinate, the rotation's after the position's).
/// @throws std::invalid_argument for a pose outside the truth's frame (its row named), a
///         noise < 0 or not finite, or robots of different cable counts.
SimulatedCampaign simulate_measurements(const core::Robot& truth, const core::Robot& nominal,
                                        const std::vector<core::Vec3>& poses, const core::EvaluationOptions& options,
                                        const MeasurementNoise& noise, std::uint64_t seed);

}  // namespace cdpr::studies
