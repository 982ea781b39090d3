#pragma once
// Measurement files (docs/calibration.md): the poses a tracker measured, with what the
// controller commanded there. Read for a fit, written by the simulation.

#include <string>
#include <vector>

#include "core/three_cable/point_evaluation.hpp"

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
  double sigma = 0.0;                        ///< the measurement's standard deviation per coordinate, m
  /// Rigid platforms: the file gave roll,pitch,yaw, the measured orientation, fitted beside
  /// the position.
  bool has_orientation = false;
  core::Vec3 rpy = core::Vec3::Zero();  ///< roll, pitch, yaw, rad
  /// The standard deviation of each component of the orientation's error (the rotation vector
  /// of R_measured^T R), rad.
  double sigma_rotation = 0.0;

  /// 3 (the position) or 6 (and the orientation).
  int coordinates() const { return has_orientation ? 6 : 3; }
};

/// A tracker: what it measures and how well (simulated campaigns, designs).
struct MeasurementNoise {
  double position = 1e-4;  ///< standard deviation per coordinate, m
  /// Rigid platforms: standard deviation of each component of the orientation's rotation
  /// vector, rad (the measured R is the true R exp([n]x), n ~ N(0, rotation^2 I)).
  double rotation = 1e-4;
  bool orientation = true;  ///< rigid platforms: the tracker measures the orientation too
};

/// The standard deviations of rows without sigma or sigma_rot columns.
struct DefaultSigma {
  double position = 1e-4;  ///< m
  double rotation = 1e-4;  ///< rad
  bool positions_only = false;  ///< ignore the orientation columns (a fit of the positions alone)
};

/// Reads a measurement file for `nominal`: x_des,y_des,z_des or L0_1..L0_m (both: the L0
/// columns are the command), x,y,z, optionally sigma (else the default's); for a rigid platform
/// optionally roll,pitch,yaw (rad) and sigma_rot (rad, else the default's). Without L0
/// columns the commands are the standard lengths of `nominal` at x_des (at
/// options.model.orientation for a rigid platform), as the controller computed them.
/// @throws std::invalid_argument naming the file and the row or column: a missing column,
///         L0 columns that are not L0_1..L0_m, a pose outside the nominal's frame, a sigma that
///         is not > 0, only some of roll,pitch,yaw, sigma_rot without them, or an orientation
///         on a point mass.
std::vector<Measurement> read_measurements(const std::string& path, const core::Robot& nominal,
                                           const core::EvaluationOptions& options, const DefaultSigma& sigma);

/// x_des,y_des,z_des of a poses file (header required, other columns ignored).
/// @throws std::invalid_argument naming the file, the row or the missing column.
std::vector<core::Vec3> read_desired_poses(const std::string& path);

/// x_des,y_des,z_des,L0_1..L0_m,x,y,z,sigma[,roll,pitch,yaw,sigma_rot], full precision, for a
/// robot of `cables` cables; the orientation columns when the measurements have them.
/// @throws std::invalid_argument when some have an orientation and others not.
void write_measurements_csv(const std::string& path, const std::vector<Measurement>& measurements, int cables);

}  // namespace cdpr::studies
