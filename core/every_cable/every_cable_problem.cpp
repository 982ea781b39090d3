#include "core/every_cable/every_cable_problem.hpp"

#include <cassert>

#include "core/cable/cable_derivatives.hpp"

namespace cdpr::core {

EveryCableProblem make_every_cable_problem(const Robot& robot, const Vec3& p_des, bool exact_dr) {
  EveryCableProblem problem;
  problem.robot = &robot;
  problem.exact_dr = exact_dr && has_exact_equilibrium(robot);
  problem.w_ext = robot.external_force();
  problem.mounts = robot.mounts();
  for (int i = 0; i < robot.cable_count(); ++i) {
    const auto k = static_cast<std::size_t>(i);
    const double L0 = standard_length<double>(robot.pulleys[k], robot.winches[k], p_des) + robot.length_offset(i);
    problem.L0.push_back(L0);
    problem.laws.push_back(robot.cable_law(i).at_length(L0));
  }
  return problem;
}

bool force_balance_with_jacobian(const EveryCableProblem& problem, const Vec3& p, Vec3* residual,
                                 Eigen::Matrix3d* jacobian) {
  assert(!problem.exact_dr);
  const Robot& robot = *problem.robot;
  Vec3 force = -problem.w_ext;
  Eigen::Matrix3d J = Eigen::Matrix3d::Zero();
  for (std::size_t i = 0; i < robot.pulleys.size(); ++i) {
    const CableGeometry<double> g =
        cable_geometry<double, GeometryOutputs::kLengths>(problem.mounts[i], robot.pulley_of(static_cast<int>(i)), p);
    if (!g.valid()) return false;
    const double stretch = g.L_TE - problem.L0[i];
    if (!(stretch > 0.0)) continue;
    const StretchLaw& law = problem.laws[i];
    force += law.tension(stretch) * g.u_E;
    if (jacobian != nullptr) {
      const CableDerivatives d = cable_derivatives(problem.mounts[i], robot.pulley_of(static_cast<int>(i)), p, g);
      J += law.pull_jacobian(stretch, g.u_E, d.grad_L_TE, d.du_E_dp);
    }
  }
  *residual = force;
  if (jacobian != nullptr) *jacobian = J;
  return true;
}

int taut_cables(const EveryCableProblem& problem, const Vec3& p) {
  const Robot& robot = *problem.robot;
  int taut = 0;
  for (std::size_t i = 0; i < robot.pulleys.size(); ++i) {
    const CableGeometry<double> g =
        cable_geometry<double, GeometryOutputs::kLengths>(problem.mounts[i], robot.pulley_of(static_cast<int>(i)), p, problem.exact_dr);
    if (!g.valid()) return 0;
    taut += g.L_TE > problem.L0[i];
  }
  return taut;
}

}  // namespace cdpr::core
