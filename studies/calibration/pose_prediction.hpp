#pragma once
// The pose a robot model predicts for one measurement: the equilibrium its commanded lengths
// reach, and how that pose moves with the identified parameters (core/equilibrium_sensitivity).
// The three-cable model hangs the platform from one of several sets; the prediction is the
// candidate set's equilibrium nearest the measured pose, chosen again at every evaluation, so
// that the fit never holds a row to another set than the one the measured robot hung from.

#include <optional>
#include <vector>

#include "core/equilibrium/equilibrium_sensitivity.hpp"
#include "studies/calibration/calibration_parameters.hpp"
#include "studies/calibration/measurement_file.hpp"

namespace cdpr::studies {

/// One measurement's candidate equations (one for every cable and rigid platforms) and the last
/// pose solved for each (the next solve's start).
struct PosePrediction {
  std::vector<core::EquilibriumEquations> candidates;
  std::vector<core::PlatformPose> poses;
  std::vector<bool> solved;  ///< at the last evaluation
  std::size_t chosen = 0;    ///< the solved candidate nearest the measured pose

  const core::EquilibriumEquations& equations() const { return candidates[chosen]; }
  const core::PlatformPose& pose() const { return poses[chosen]; }
};

/// The candidates of `m` on `robot` and their equilibria: for the three-cable model every set
/// core::evaluate_point_with_lengths solves (feasible or not: the limits of feasibility do not
/// apply to a measured robot), else every cable. Nothing, with the status in `status`, where
/// the model holds no equilibrium.
std::optional<PosePrediction> predict_pose(const core::Robot& robot, const Measurement& m,
                                           const core::EvaluationOptions& options, core::SetStatus* status);

/// Re-solves every candidate on `robot` (other parameters), by Newton's method from its last
/// pose, the full solver from p_des when that fails, and chooses the one nearest `measured`.
/// False when none converges.
bool update_pose(const core::Robot& robot, const core::EvaluationOptions& options, const core::Vec3& measured,
                 PosePrediction* prediction);

/// d x / d theta of the chosen candidate's solved pose on parameters.robot_at(theta), one column
/// per parameter: rows p (m per unit) and, for a rigid platform, the local rotation w of
/// R exp([w]x) (rad per unit). False where the derivatives fail.
/// @throws std::invalid_argument when a varied robot is not valid.
bool prediction_derivatives(const CalibrationParameters& parameters, const std::vector<double>& theta,
                            const core::EvaluationOptions& options, const PosePrediction& prediction, Eigen::MatrixXd* dx);

}  // namespace cdpr::studies
