#include "core/compensation/pretensioned_controller.hpp"

#include "core/compensation/three_cable_compensation.hpp"
#include "core/model/tension_limits.hpp"

namespace cdpr::core {

Robot standard_model(const Robot& robot) {
  Robot standard = robot;
  standard.pulley = PulleyDesign{Joint::kNone, 0.0, 0.0};
  standard.cable_pulleys.clear();
  return standard;
}

namespace {

// The standard model's statics at (p, R): W = [u_i; (R b_i) x u_i], u_i the unit vector from
// B_i towards A_i, the wrench -w_g, and the standard lengths; false where B_i sits on A_i.
bool standard_statics(const Robot& robot, const Vec3& p, const Mat3& R, Eigen::MatrixXd* W, Eigen::VectorXd* wrench,
                      std::vector<double>* lengths) {
  const int m = robot.cable_count();
  const bool rigid = robot.rigid_platform();
  const Vec3 weight = robot.external_force();
  *W = Eigen::MatrixXd::Zero(rigid ? 6 : 3, m);
  *wrench = Eigen::VectorXd::Zero(rigid ? 6 : 3);
  wrench->head<3>() = -weight;
  if (rigid) wrench->tail<3>() = -(R * robot.center_of_mass).cross(weight);
  lengths->clear();
  for (int i = 0; i < m; ++i) {
    const auto k = static_cast<std::size_t>(i);
    const Vec3 arm = R * robot.anchor(i);
    const Vec3 to_pulley = robot.pulleys[k] - (p + arm);
    const double free_length = to_pulley.norm();
    if (!(free_length > 1e-12)) return false;
    const Vec3 u = to_pulley / free_length;
    W->col(i).head<3>() = u;
    if (rigid) W->col(i).tail<3>() = arm.cross(u);
    lengths->push_back(free_length + (robot.pulleys[k] - robot.winches[k]).norm());
  }
  return true;
}

}  // namespace

PretensionedCommand pretensioned_command(const Robot& robot, const Vec3& p_des, const Mat3& R_des, const ModelOptions& model) {
  const Mat3 R = robot.rigid_platform() ? R_des : Mat3::Identity();
  Eigen::MatrixXd W;
  Eigen::VectorXd wrench;
  std::vector<double> standard;
  PretensionedCommand out;
  if (!standard_statics(robot, p_des, R, &W, &wrench, &standard)) return out;
  // Planned kZeroTension inside the bounds, as every compensation, so that the solved tensions
  // (the planned ones to rounding, with joint none) meet the limits whatever the rounding.
  out.planned = distribute_forces(W, wrench, minimum_tension(robot, model) + CompensatedSet::kZeroTension,
                                  robot.cable.max_tension - CompensatedSet::kZeroTension);
  if (!out.planned.feasible()) return out;
  for (int i = 0; i < robot.cable_count(); ++i) {
    const auto k = static_cast<std::size_t>(i);
    const double strain = robot.cable_law(i, model.elastic).strain(out.planned.tensions[i]);
    // The controller's model is the standard one: it does not know the encoders' offsets, which
    // the winches add to what it commands (as with the standard controller's L_TS).
    out.lengths.push_back(standard[k] / (1.0 + strain));
  }
  return out;
}

}  // namespace cdpr::core
