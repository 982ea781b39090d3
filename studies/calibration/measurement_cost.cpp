#include "studies/calibration/measurement_cost.hpp"

#include <stdexcept>

namespace cdpr::studies {

std::vector<double> FitContext::values(const double* z) const {
  std::vector<double> theta = nominal;
  for (std::size_t j = 0; j < theta.size(); ++j) theta[j] += scale[j] * z[j];
  return theta;
}

MeasurementCost::MeasurementCost(const FitContext* context, PosePrediction prediction, const Measurement& measurement)
    : context_(context),
      measured_(measurement),
      R_measured_(core::rotation_from_rpy(measurement.rpy)),
      prediction_(std::move(prediction)) {
  set_num_residuals(measurement.coordinates());
  mutable_parameter_block_sizes()->push_back(context->parameters->size());
}

core::Vec3 MeasurementCost::rotation_error(const core::Mat3& R) const { return core::rotation_log(R_measured_.transpose() * R); }

bool MeasurementCost::Evaluate(double const* const* parameters, double* residuals, double** jacobians) const {
  const std::vector<double> theta = context_->values(parameters[0]);
  try {
    const core::Robot robot = context_->parameters->robot_at(theta);
    if (!update_pose(robot, context_->options, measured_.measured, &prediction_)) return false;
    const core::Vec3 dp = (prediction_.pose().p - measured_.measured) / measured_.sigma;
    const core::Vec3 phi = measured_.has_orientation ? rotation_error(prediction_.pose().R) : core::Vec3::Zero();
    for (int k = 0; k < 3; ++k) residuals[k] = dp[k];
    for (int k = 3; k < num_residuals(); ++k) residuals[k] = phi[k - 3] / measured_.sigma_rotation;
    if (jacobians == nullptr || jacobians[0] == nullptr) return true;
    Eigen::MatrixXd dx;
    if (!prediction_derivatives(*context_->parameters, theta, context_->options, prediction_, &dx)) return false;
    Eigen::MatrixXd rows(num_residuals(), dx.cols());
    rows.topRows(3) = dx.topRows(3) / measured_.sigma;
    // d log(R_m^T R exp([w]x)) / dw at w = 0 is the inverse right Jacobian at phi.
    if (measured_.has_orientation) rows.bottomRows(3) = core::right_jacobian(phi).inverse() * dx.bottomRows(3) / measured_.sigma_rotation;
    const Eigen::Index n = dx.cols();
    for (Eigen::Index k = 0; k < rows.rows(); ++k) {
      for (Eigen::Index j = 0; j < n; ++j) jacobians[0][k * n + j] = rows(k, j) * context_->scale[static_cast<std::size_t>(j)];
    }
    return true;
  } catch (const std::invalid_argument&) {
    return false;  // parameters where the robot is not valid: Ceres shortens the step
  }
}

}  // namespace cdpr::studies
