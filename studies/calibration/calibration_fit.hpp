#pragma once
// Calibration from measured poses (docs/calibration.md): the identified parameters that make
// the model's equilibria match the measurements, by a ceres::Problem with one residual block
// per measurement; their covariance (ceres::Covariance); and what the measurements cannot
// tell apart (the singular values of the column-scaled Jacobian).

#include <Eigen/Core>
#include <string>
#include <vector>

#include "studies/calibration/calibration_parameters.hpp"
#include "studies/calibration/identifiability.hpp"
#include "studies/calibration/measurement_file.hpp"

namespace cdpr::studies {

/// A robust loss on each measurement's whitened residual (ceres::HuberLoss, CauchyLoss).
struct RobustLoss {
  enum class Kind { kNone, kHuber, kCauchy } kind = Kind::kNone;
  double delta = 0.0;  ///< in standard deviations
};

/// "none", "huber:DELTA" or "cauchy:DELTA". @throws std::invalid_argument otherwise.
RobustLoss parse_loss(const std::string& text);
std::string to_string(const RobustLoss& loss);

struct FitOptions {
  RobustLoss loss;
  int max_iterations = 100;
  /// Relative singular value of the column-scaled Jacobian below which a combination of
  /// parameters is not identifiable.
  double rank_tolerance = 1e-7;
};

struct FittedParameter {
  CalibrationParameter parameter;
  double estimate = 0.0;
  double sigma = 0.0;          ///< standard deviation, the parameter's unit
  bool identifiable = true;    ///< false: part of a combination the measurements do not fix
};

struct MeasurementResidual {
  std::size_t row = 0;
  Measurement measurement;
  core::Vec3 before = core::Vec3::Zero();  ///< predicted minus measured with the nominal, m
  core::Vec3 after = core::Vec3::Zero();   ///< with the estimate, m
  /// Measured orientations: log(R_measured^T R_predicted) with the nominal and the estimate, rad.
  core::Vec3 rotation_before = core::Vec3::Zero();
  core::Vec3 rotation_after = core::Vec3::Zero();
  /// |(after / sigma, rotation_after / sigma_rot)|: the whitened residual's norm.
  double normalised = 0.0;
  /// normalised beyond the 99.9 % quantile of chi with 3 degrees of freedom (6 with the
  /// orientation)
  bool outlier = false;
};

struct CalibrationResult {
  std::vector<FittedParameter> parameters;
  Eigen::MatrixXd covariance;   ///< of the estimates, in the parameters' units
  Eigen::MatrixXd correlation;
  Identifiability identifiability;
  std::vector<MeasurementResidual> residuals;
  std::vector<std::pair<std::size_t, core::SetStatus>> excluded;  ///< rows the nominal model holds no equilibrium for
  double rms_before = 0.0;  ///< per coordinate, m
  double rms_after = 0.0;
  /// Over the rows with a measured orientation, per component of the rotation vector, rad
  /// (0 without such rows).
  std::size_t oriented = 0;  ///< rows with a measured orientation
  double rms_rotation_before = 0.0;
  double rms_rotation_after = 0.0;
  double outlier_threshold = 0.0;  ///< of `normalised`, rows without a measured orientation
  double outlier_threshold_oriented = 0.0;  ///< rows with one
  int iterations = 0;
  std::string termination;  ///< Ceres' brief report
  RobustLoss loss;
  core::Robot calibrated;
};

/// Fits `parameters` to `measurements` on `nominal`'s model (options: the model flags).
/// Measured orientations (rigid platforms) are fitted beside the positions.
/// @throws std::invalid_argument when fewer coordinates are measured than parameters are
///         identified (before any solve, and again without the excluded rows).
CalibrationResult calibrate(const core::Robot& nominal, const core::EvaluationOptions& options,
                            const std::vector<Measurement>& measurements, const CalibrationParameters& parameters,
                            const FitOptions& fit);

}  // namespace cdpr::studies
