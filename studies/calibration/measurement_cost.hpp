#pragma once
// One measurement's residual block for Ceres: (p_predicted - p_measured) / sigma and, when the
// orientation was measured, log(R_measured^T R_predicted) / sigma_rot (the rotation vector of
// the orientation's error, in the platform frame); the prediction the model's equilibrium, its
// Jacobian by the implicit function theorem. The optimiser's variables z are scaled:
// theta_j = nominal_j + scale_j z_j.

#include <ceres/cost_function.h>

#include <vector>

#include "studies/calibration/calibration_parameters.hpp"
#include "core/math/rotation.hpp"
#include "studies/calibration/pose_prediction.hpp"

namespace cdpr::studies {

/// What every measurement's block shares, read-only.
struct FitContext {
  const CalibrationParameters* parameters = nullptr;
  core::EvaluationOptions options;
  std::vector<double> nominal;  ///< theta at z = 0
  std::vector<double> scale;    ///< theta per unit of z

  std::vector<double> values(const double* z) const;
};

class MeasurementCost final : public ceres::CostFunction {
 public:
  MeasurementCost(const FitContext* context, PosePrediction prediction, const Measurement& measurement);
  bool Evaluate(double const* const* parameters, double* residuals, double** jacobians) const override;
  const PosePrediction& prediction() const { return prediction_; }

  /// The orientation's error of a predicted R: log(R_measured^T R), rad.
  core::Vec3 rotation_error(const core::Mat3& R) const;

 private:
  const FitContext* context_;
  Measurement measured_;
  core::Mat3 R_measured_;
  // The last equilibrium: the next solve's start (Ceres evaluates each block in turn).
  mutable PosePrediction prediction_;
};

}  // namespace cdpr::studies
