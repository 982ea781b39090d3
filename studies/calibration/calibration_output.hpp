#pragma once
// What `cdpr calibrate fit` writes (docs/calibration.md): the calibrated robot file,
// summary.json, residuals.csv, report.md and its residual figure.

#include <nlohmann/json.hpp>
#include <string>

#include "studies/calibration/calibration_fit.hpp"

namespace cdpr::studies {

/// Where the fit's inputs came from, for the summary and the report.
struct CalibrationSource {
  std::string robot;         ///< --robot as given
  std::string measurements;  ///< the file
  nlohmann::json model;      ///< the model options (core::options_to_json)
};

/// The summary: parameters (name, unit, nominal, estimate, sigma, identifiable), correlation
/// and covariance, residual RMS before and after, outliers, excluded rows, identifiability.
nlohmann::json calibration_json(const CalibrationResult& result, const CalibrationSource& source);

/// Writes DIR/calibrated_robot.json, summary.json, residuals.csv, report.md and
/// residuals.png (with gnuplot). DIR is created.
void write_calibration(const std::string& dir, const CalibrationResult& result, const CalibrationSource& source);

}  // namespace cdpr::studies
