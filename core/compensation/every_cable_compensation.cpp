#include "core/compensation/every_cable_compensation.hpp"

#include <algorithm>
#include <stdexcept>

#include "core/every_cable/every_cable_equilibrium.hpp"
#include "core/cable/cable_geometry.hpp"
#include "core/compensation/three_cable_compensation.hpp"
#include "core/model/tension_limits.hpp"

namespace cdpr::core {

Statics every_cable_statics(const Robot& robot, const Vec3& p, const Mat3& R, bool exact_dr) {
  const int m = robot.cable_count();
  const bool rigid = robot.rigid_platform();
  const Vec3 weight = robot.external_force();
  Statics s;
  s.structure = Eigen::MatrixXd::Zero(rigid ? 6 : 3, m);
  s.wrench = Eigen::VectorXd::Zero(rigid ? 6 : 3);
  s.wrench.head<3>() = weight;
  if (rigid) s.wrench.tail<3>() = (R * robot.center_of_mass).cross(weight);
  for (int i = 0; i < m; ++i) {
    const Vec3 arm = R * robot.anchor(i);
    const CableGeometry<double> g = cable_geometry<double, GeometryOutputs::kLengths>(
        robot.mount(i), robot.pulley_of(i), Vec3(p + arm), exact_dr);
    if (!g.valid()) return s;
    s.structure.col(i).head<3>() = g.u_E;
    if (rigid) s.structure.col(i).tail<3>() = arm.cross(g.u_E);
    s.path.push_back(g.L_TE);
  }
  s.valid = true;
  return s;
}

EveryCableCommand compensate_every_cable(const Robot& robot, const Vec3& p_des, const Mat3& R_des, const ModelOptions& model) {
  require_straight_compensation(model);
  const Mat3 R = robot.rigid_platform() ? R_des : Mat3::Identity();
  EveryCableCommand c;
  c.lower = minimum_tension(robot, model);
  c.upper = robot.cable.max_tension;
  c.standard = standard_lengths(robot, p_des, R);
  const Statics statics = every_cable_statics(robot, p_des, R, model.exact_dr && has_exact_equilibrium(robot));
  if (!statics.valid) return c;
  c.valid = true;
  // Planned within kZeroTension of the bounds, so that the solved tensions (the planned ones
  // to rounding) meet the solver's limits: T_a, --min-tension, and > 0 under --strict.
  c.distribution = distribute_forces(statics.structure, statics.wrench, c.lower + CompensatedSet::kZeroTension,
                                     c.upper - CompensatedSet::kZeroTension);
  if (!c.distribution.feasible()) return c;
  for (int i = 0; i < robot.cable_count(); ++i) {
    const auto k = static_cast<std::size_t>(i);
    const CableLaw law = robot.cable_law(i, model.elastic);
    c.compensated.push_back(statics.path[k] / (1.0 + law.strain(c.distribution.tensions[i])) - robot.length_offset(i));
  }
  return c;
}

namespace {

// A point mass on every cable, in the rigid platform's result (R = I, no moment).
RigidResult as_rigid_result(const EveryCableResult& a) {
  RigidResult r;
  r.status = a.status;
  r.p_des = a.p_des;
  r.p = a.p;
  r.error = a.error;
  r.tensions = a.tensions;
  r.slack = a.slack;
  r.force_residual = a.force_residual;
  r.iterations = a.iterations;
  return r;
}

}  // namespace

RigidResult solve_with_every_cable(const Robot& robot, const Vec3& p_des, const Mat3& R_des, const EvaluationOptions& options,
                              const CommandedLengths* commanded) {
  if (robot.rigid_platform()) {
    return solve_rigid_platform(robot, p_des, R_des, options, RigidJacobian::kAnalytic, commanded);
  }
  return as_rigid_result(solve_every_cable(robot, p_des, options, EveryCableMethod::kForceBalance, commanded));
}

EveryCableCompensation compensate_every_cable_point(const Robot& robot, const Vec3& p_des, const Mat3& R_des,
                                                 const EvaluationOptions& options, const Vec3& start_offset) {
  if (!options.model.elastic) {
    throw std::invalid_argument("compensating every cable needs elastic cables: with rigid cables the lengths "
                                "over-determine the pose (use --cables best3 with --rigid)");
  }
  require_inside_frame(robot, p_des);
  const Mat3 R = robot.rigid_platform() ? R_des : Mat3::Identity();
  EveryCableCompensation out;
  out.command = compensate_every_cable(robot, p_des, R, options.model);
  out.standard = solve_with_every_cable(robot, p_des, R, options, nullptr);
  if (!out.command.holds()) {
    out.compensated.status = SetStatus::kInaccessible;
    out.compensated.p_des = p_des;
    out.compensated.R_des = R;
    return out;
  }
  const CommandedLengths commanded{out.command.compensated, start_offset};
  out.compensated = solve_with_every_cable(robot, p_des, R, options, &commanded);
  return out;
}

}  // namespace cdpr::core
