#include "core/compensation/pretensioned_controller.hpp"

#include "core/compensation/every_cable_compensation.hpp"

namespace cdpr::core {

Robot standard_model(const Robot& robot) {
  Robot standard = robot;
  standard.pulley = PulleyDesign{Joint::kNone, 0.0, 0.0};
  standard.cable_pulleys.clear();
  return standard;
}

PretensionedCommand pretensioned_command(const Robot& robot, const Vec3& p_des, const Mat3& R_des, const ModelOptions& model) {
  // The standard model's compensation is the pretensioned controller: its paths are L_TS and
  // its directions the standard ones (u_i from B_i towards A_i), the planning the same.
  ModelOptions straight = model;
  straight.cable_shape = CableShape::kStraight;  // the controller's model has straight cables
  straight.exact_dr = false;
  const EveryCableCommand c = compensate_every_cable(standard_model(robot), p_des, R_des, straight);
  PretensionedCommand out;
  out.planned = c.distribution;
  if (c.holds()) out.lengths = c.compensated;
  return out;
}

}  // namespace cdpr::core
