#pragma once
// Measurement files (docs/calibration.md): the poses a tracker measured, with what the
// controller commanded there. Read for a fit, written by the simulation.

#include <string>
#include <vector>

#include "core/point_evaluation.hpp"

namespace cdpr::studies {

struct Measurement {
  std::size_t row = 0;  ///< 1-based data row of the file
  /// The pose the standard controller was asked for; without x_des columns, the measured pose.
  core::Vec3 p_des = core::Vec3::Zero();
  bool has_desired = false;  ///< the file gave x_des,y_des,z_des
  /// L0_1..L0_m, m: the commanded lengths (the unstretched length is the command plus the
  /// cable's length offset)
  std::vector<double> commanded;
  core::Vec3 measured = core::Vec3::Zero();  ///< m
  core::Vec3 rpy = core::Vec3::Zero();  ///< rigid platforms: roll, pitch, yaw (rad; simulated: noiseless, not fitted)
  double sigma = 0.0;                   ///< the measurement's standard deviation per coordinate, m
};

/// Reads a measurement file for `nominal`: x_des,y_des,z_des or L0_1..L0_m (both: the L0
/// columns are the command), x,y,z, optionally sigma (else `default_sigma`). Without L0
/// columns the commands are the standard lengths of `nominal` at x_des (at
/// options.model.orientation for a rigid platform), as the controller computed them.
/// @throws std::invalid_argument naming the file and the row or column: a missing column,
///         L0 columns that are not L0_1..L0_m, a pose outside the nominal's frame, a sigma that
///         is not > 0.
std::vector<Measurement> read_measurements(const std::string& path, const core::Robot& nominal,
                                           const core::EvaluationOptions& options, double default_sigma);

/// x_des,y_des,z_des of a poses file (header required, other columns ignored).
/// @throws std::invalid_argument naming the file, the row or the missing column.
std::vector<core::Vec3> read_desired_poses(const std::string& path);

/// x_des,y_des,z_des,L0_1..L0_m,x,y,z[,roll,pitch,yaw],sigma, full precision, for a robot of
/// `cables` cables.
void write_measurements_csv(const std::string& path, const std::vector<Measurement>& measurements, int cables, bool rigid);

}  // namespace cdpr::studies
