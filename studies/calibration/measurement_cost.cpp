#include "studies/calibration/measurement_cost.hpp"

#include <stdexcept>

namespace cdpr::studies {

std::vector<double> FitContext::values(const double* z) const {
  std::vector<double> theta = nominal;
  for (std::size_t j = 0; j < theta.size(); ++j) theta[j] += scale[j] * z[j];
  return theta;
}

MeasurementCost::MeasurementCost(const FitContext* context, PosePrediction prediction, const Measurement& measurement)
    : context_(context), measured_(measurement.measured), sigma_(measurement.sigma), prediction_(std::move(prediction)) {
  set_num_residuals(3);
  mutable_parameter_block_sizes()->push_back(context->parameters->size());
}

bool MeasurementCost::Evaluate(double const* const* parameters, double* residuals, double** jacobians) const {
  const std::vector<double> theta = context_->values(parameters[0]);
  try {
    const core::Robot robot = context_->parameters->robot_at(theta);
    if (!update_pose(robot, context_->options, measured_, &prediction_)) return false;
    for (int k = 0; k < 3; ++k) residuals[k] = (prediction_.pose().p[k] - measured_[k]) / sigma_;
    if (jacobians == nullptr || jacobians[0] == nullptr) return true;
    Eigen::MatrixXd dx;
    if (!position_derivatives(*context_->parameters, theta, context_->options, prediction_, &dx)) return false;
    const int n = context_->parameters->size();
    for (int k = 0; k < 3; ++k) {
      for (int j = 0; j < n; ++j) jacobians[0][k * n + j] = dx(k, j) * context_->scale[static_cast<std::size_t>(j)] / sigma_;
    }
    return true;
  } catch (const std::invalid_argument&) {
    return false;  // parameters where the robot is not valid: Ceres shortens the step
  }
}

}  // namespace cdpr::studies
