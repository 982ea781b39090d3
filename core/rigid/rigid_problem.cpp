#include "core/rigid/rigid_problem.hpp"

#include <algorithm>
#include <cassert>
#include <limits>

#include "core/cable/cable_derivatives.hpp"

namespace cdpr::core {

double standard_length(const Robot& robot, int i, const Vec3& p, const Mat3& R) {
  const auto k = static_cast<std::size_t>(i);
  return standard_length<double>(robot.pulleys[k], robot.winches[k], attachment(robot, i, p, R));
}

std::vector<double> standard_lengths(const Robot& robot, const Vec3& p, const Mat3& R) {
  std::vector<double> lengths;
  for (int i = 0; i < robot.cable_count(); ++i) lengths.push_back(standard_length(robot, i, p, R));
  return lengths;
}

RigidProblem make_rigid_problem(const Robot& robot, const Vec3& p_des, const Mat3& R_des, bool exact_dr) {
  RigidProblem problem;
  problem.robot = &robot;
  problem.exact_dr = exact_dr && has_exact_equilibrium(robot);
  problem.mounts = robot.mounts();
  // The controller's standard model at the desired pose (MODEL.md §9).
  const std::vector<double> standard = standard_lengths(robot, p_des, R_des);
  double axial = 0.0;
  for (int i = 0; i < robot.cable_count(); ++i) {
    axial += robot.axial_stiffness(i);
    const auto k = static_cast<std::size_t>(i);
    const double L0 = standard[k] + robot.length_offset(i);
    problem.L0.push_back(L0);
    problem.laws.push_back(robot.cable_law(i).at_length(L0));
  }
  problem.wrench_tolerance = std::max(kWrenchTolerance, std::numeric_limits<double>::epsilon() * axial);
  return problem;
}

void add_cable_jacobian(const Mat3& K, const Mat3& R, const Vec3& b, const Vec3& f_body, Mat6* J) {
  const Mat3 b_x = skew(b);
  const Mat3 K_R_b = K * R * b_x;
  J->block<3, 3>(0, 0) -= K;
  J->block<3, 3>(0, 3) += K_R_b;
  J->block<3, 3>(3, 0) -= b_x * R.transpose() * K;
  J->block<3, 3>(3, 3) += b_x * (skew(f_body) + R.transpose() * K_R_b);
}

bool platform_wrench_keeping_cables(const RigidProblem& problem, const Vec3& p, const Mat3& R, Vec6* residual,
                                    std::vector<CableGeometry<double>>* cables) {
  assert(!problem.exact_dr);
  const Robot& robot = *problem.robot;
  const Vec3 weight(0.0, 0.0, -robot.platform_mass * robot.gravity);
  Vec3 force = weight;
  Vec3 moment = (R * robot.center_of_mass).cross(weight);
  cables->clear();
  for (int i = 0; i < robot.cable_count(); ++i) {
    const auto k = static_cast<std::size_t>(i);
    const Vec3 arm = R * robot.anchor(i);
    cables->push_back(
        cable_geometry<double, GeometryOutputs::kLengths>(problem.mounts[k], robot.pulley_of(i), p + arm));
    const CableGeometry<double>& g = cables->back();
    if (!g.valid()) return false;
    const double stretch = g.L_TE - problem.L0[k];
    if (!(stretch > 0.0)) continue;
    const Vec3 f = -problem.laws[k].tension(stretch) * g.u_E;
    force += f;
    moment += arm.cross(f);
  }
  residual->head<3>() = force;
  residual->tail<3>() = R.transpose() * moment;
  return true;
}

Mat6 platform_wrench_jacobian(const RigidProblem& problem, const Vec3& p, const Mat3& R,
                              const std::vector<CableGeometry<double>>& cables) {
  const Robot& robot = *problem.robot;
  Mat6 J = Mat6::Zero();
  for (int i = 0; i < robot.cable_count(); ++i) {
    const auto k = static_cast<std::size_t>(i);
    const CableGeometry<double>& g = cables[k];
    const double stretch = g.L_TE - problem.L0[k];
    if (!(stretch > 0.0)) continue;
    const StretchLaw& law = problem.laws[k];
    const Vec3 f = -law.tension(stretch) * g.u_E;
    const Vec3 arm = R * robot.anchor(i);
    const Vec3 B = p + arm;
    const CableDerivatives d = cable_derivatives(problem.mounts[k], robot.pulley_of(i), B, g);
    add_cable_jacobian(law.pull_jacobian(stretch, g.u_E, d.grad_L_TE, d.du_E_dp), R, robot.anchor(i), R.transpose() * f, &J);
  }
  const Vec3 weight(0.0, 0.0, -robot.platform_mass * robot.gravity);
  J.block<3, 3>(3, 3) += skew(robot.center_of_mass) * skew(R.transpose() * weight);
  return J;
}

bool platform_wrench_with_jacobian(const RigidProblem& problem, const Vec3& p, const Mat3& R, Vec6* residual,
                                   Mat6* jacobian) {
  std::vector<CableGeometry<double>> cables;
  if (!platform_wrench_keeping_cables(problem, p, R, residual, &cables)) return false;
  if (jacobian != nullptr) *jacobian = platform_wrench_jacobian(problem, p, R, cables);
  return true;
}

bool platform_energy_gradient(const RigidProblem& problem, const Vec3& p, const Mat3& R_k, const Vec3& w,
                              double* energy, Vec6* gradient) {
  Vec6 r;
  if (!platform_energy<double>(problem, p, R_k, w, energy) || !platform_wrench<double>(problem, p, R_k, w, &r)) {
    return false;
  }
  gradient->head<3>() = -r.head<3>();
  gradient->tail<3>() = -(right_jacobian(w).transpose() * r.tail<3>());
  return true;
}

int taut_cables(const RigidProblem& problem, const Vec3& p, const Mat3& R) {
  const Robot& robot = *problem.robot;
  int taut = 0;
  for (int i = 0; i < robot.cable_count(); ++i) {
    const auto k = static_cast<std::size_t>(i);
    const CableGeometry<double> g = cable_geometry<double, GeometryOutputs::kLengths>(
        problem.mounts[k], robot.pulley_of(i), attachment(robot, i, p, R), problem.exact_dr);
    if (!g.valid()) return 0;
    taut += g.L_TE > problem.L0[k];
  }
  return taut;
}

}  // namespace cdpr::core
