#pragma once
// The all-cable force balance and potential energy of MODEL.md §8, for one commanded pose:
// what the equilibrium solvers evaluate, with its analytic Jacobian.

#include <Eigen/Core>
#include <vector>

#include "core/cable/cable_geometry.hpp"
#include "core/cable/cable_law.hpp"
#include "core/robot/robot.hpp"

namespace cdpr::core {

/// Everything constant while solving one p_des.
struct EveryCableProblem {
  const Robot* robot = nullptr;
  bool exact_dr = false;          ///< exact universal-joint equilibrium (MODEL.md §3)
  std::vector<double> L0;         ///< unstretched lengths L_TS,i(p_des), m
  std::vector<StretchLaw> laws;   ///< each cable's law at its L0 (E_i S / L0_i for the linear law)
  Vec3 w_ext = Vec3::Zero();      ///< (0, 0, -M g), N
  std::vector<CableMount> mounts; ///< each cable's A, C and swivel axis
};

EveryCableProblem make_every_cable_problem(const Robot& robot, const Vec3& p_des, bool exact_dr);

/// sum_i t_i(p) u_Ei(p) - w_ext, N, with t_i the law's tension of max(0, L_TE,i - L0_i); false where a
/// cable's geometry breaks (the residual is then left unset).
template <typename T>
bool force_balance(const EveryCableProblem& problem, const Vec3T<T>& p, Vec3T<T>* residual) {
  const Robot& robot = *problem.robot;
  Vec3T<T> force = -problem.w_ext.cast<T>();
  for (std::size_t i = 0; i < robot.pulleys.size(); ++i) {
    const CableGeometry<T> g = cable_geometry<T, GeometryOutputs::kLengths>(problem.mounts[i], robot.pulley_of(static_cast<int>(i)),
                                                                             p, problem.exact_dr);
    if (!g.valid()) return false;
    const T stretch = g.L_TE - T(problem.L0[i]);
    if (stretch > T(0.0)) force += problem.laws[i].tension(stretch) * g.u_E;
  }
  *residual = force;
  return true;
}

/// The force balance and its analytic Jacobian d/dp (core/cable/cable_derivatives.hpp):
/// J = sum over taut cables of t_i' u_Ei grad L_TE,i + t_i du_Ei/dp (k_i (u_Ei grad L_TE,i +
/// (L_TE,i - L0_i) du_Ei/dp) for the linear law).
/// @pre the exact-DR option is off (its lever arm is a fixed point: use Jets there).
bool force_balance_with_jacobian(const EveryCableProblem& problem, const Vec3& p, Vec3* residual,
                                 Eigen::Matrix3d* jacobian);

/// V(p) = sum_i e_i((L_TE,i - L0_i)_+) - w_ext . p, J, e_i the law's energy (k_i s^2 / 2 for the
/// linear law): its stationary points are the
/// equilibria for SR pulleys and exact DR (for the bisector DR the force balance is the
/// definition). False where a cable's geometry breaks.
template <typename T>
bool potential_energy(const EveryCableProblem& problem, const Vec3T<T>& p, T* energy) {
  const Robot& robot = *problem.robot;
  T v = -problem.w_ext.cast<T>().dot(p);
  for (std::size_t i = 0; i < robot.pulleys.size(); ++i) {
    const CableGeometry<T> g = cable_geometry<T, GeometryOutputs::kLengths>(problem.mounts[i], robot.pulley_of(static_cast<int>(i)),
                                                                             p, problem.exact_dr);
    if (!g.valid()) return false;
    const T stretch = g.L_TE - T(problem.L0[i]);
    if (stretch > T(0.0)) v += problem.laws[i].energy(stretch);
  }
  *energy = v;
  return true;
}

/// Cables whose path at p is longer than their unstretched length (0 where geometry breaks).
int taut_cables(const EveryCableProblem& problem, const Vec3& p);

}  // namespace cdpr::core
