#pragma once
// Simulated measurements (docs/calibration.md): the pose a "true" robot reaches at each
// desired pose when the controller commands the standard lengths of its nominal model, plus
// seeded Gaussian noise, as a measurement file the calibration reads. For planning a
// campaign before buying tracker time, and for the tests.

#include <cstdint>
#include <string>
#include <vector>

#include "core/point_evaluation.hpp"

namespace cdpr::studies {

struct Measurement {
  std::size_t row = 0;                  ///< 1-based row of the poses file
  core::Vec3 p_des = core::Vec3::Zero();
  /// L0_1..L0_m, m: the commanded lengths, the nominal standard model's (the unstretched
  /// length is the command plus the true cable's length offset)
  std::vector<double> commanded;
  core::Vec3 measured = core::Vec3::Zero();  ///< the truth's equilibrium plus noise, m
  core::Vec3 rpy = core::Vec3::Zero();  ///< rigid platforms: measured roll, pitch, yaw (rad, noiseless)
  double sigma = 0.0;                   ///< the noise's standard deviation, m
};

struct SimulatedCampaign {
  std::vector<Measurement> measurements;
  /// Desired poses the truth cannot hold with the command (row, status): not measured.
  std::vector<std::pair<std::size_t, core::SetStatus>> skipped;
};

/// The truth's equilibrium for the nominal's standard command at each pose: the best-three
/// model's feasible set of smallest error, or every cable (--cables all, rigid platforms at
/// options.model.orientation); noise N(0, noise^2) on each coordinate, from `seed`, the same
/// draws whatever else changes (keyed by row and coordinate).
/// @throws std::invalid_argument for a pose outside the truth's frame (its row named), a
///         noise < 0 or not finite, or robots of different cable counts.
SimulatedCampaign simulate_measurements(const core::Robot& truth, const core::Robot& nominal,
                                        const std::vector<core::Vec3>& poses, const core::EvaluationOptions& options,
                                        double noise, std::uint64_t seed);

/// x_des,y_des,z_des of a poses file (header required, other columns ignored).
/// @throws std::invalid_argument naming the file, the row or the missing column.
std::vector<core::Vec3> read_desired_poses(const std::string& path);

/// x_des,y_des,z_des,L0_1..L0_m (the commanded lengths),x,y,z[,roll,pitch,yaw],sigma, full
/// precision, for a robot of `cables` cables.
void write_measurements_csv(const std::string& path, const SimulatedCampaign& campaign, int cables, bool rigid);

}  // namespace cdpr::studies
