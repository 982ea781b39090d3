#pragma once
// A calibration's result as an uncertainty on the robot: robots drawn from the Gaussian of its
// estimate and covariance, for the error a compensating controller keeps when it trusts the
// calibrated model (docs/compensation.md).

#include <Eigen/Core>
#include <cstdint>
#include <string>
#include <vector>

#include "core/three_cable/point_evaluation.hpp"

namespace cdpr::studies {

struct CalibrationPosterior {
  core::Robot calibrated;          ///< DIR/calibrated_robot.json: the parameters at their estimates
  std::vector<std::string> names;  ///< the identified parameters
  std::vector<double> estimate;    ///< their estimates, their units
  Eigen::MatrixXd covariance;      ///< their covariance
  std::string model;               ///< the fit's model options (summary.json "model"), compact JSON
};

/// Reads a `cdpr calibrate fit` folder (calibrated_robot.json and summary.json).
/// @throws std::invalid_argument naming the file when one is missing or malformed.
CalibrationPosterior read_calibration(const std::string& dir);

/// `count` robots with the identified parameters drawn from N(estimate, covariance): estimate
/// + D V Λ^½ z, D the σ, V Λ Vᵀ the correlation (the null directions of a rank-deficient fit
/// carry no spread), z standard normal keyed by (seed, draw, eigen-direction): the same robots
/// on every machine.
/// @throws std::invalid_argument for a draw that is not a valid robot (naming it).
std::vector<core::Robot> posterior_robots(const CalibrationPosterior& posterior, const core::EvaluationOptions& options,
                                          int count, std::uint64_t seed);

}  // namespace cdpr::studies
