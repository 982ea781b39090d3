#pragma once
// The wrench on a rigid platform (MODEL.md §9) for the lengths commanded at one desired
// pose: what the six-equation equilibrium solvers evaluate, with its analytic Jacobian.
//
// Unknowns: the reference point p and a local rotation w, R = R_k exp([w]x) about the
// current orientation R_k, so that no Euler angle (and no singularity) enters the solve.
// Residual: the force F = sum_i f_i + W (N) and the moment about P expressed in the
// platform frame, R^T M with M = sum_i (R b_i) x f_i + (R c) x W (N m); f_i = -t_i u_Ei
// pulls B_i = p + R b_i towards the tangent point D_i, W = (0, 0, -M g) acts at G = p + R c.
// These are the generalised forces of (p, w), minus the gradient of the potential energy
// where it exists (SR, none, exact DR): the stiffness is minus their Jacobian.

#include <Eigen/Core>
#include <vector>

#include "core/cable/cable_geometry.hpp"
#include "core/cable/cable_law.hpp"
#include "core/math/rotation.hpp"
#include "core/robot/robot.hpp"

namespace cdpr::core {

template <typename T>
using Vec6T = Eigen::Matrix<T, 6, 1>;
using Vec6 = Vec6T<double>;
using Mat6 = Eigen::Matrix<double, 6, 6>;

struct RigidProblem {
  const Robot* robot = nullptr;
  bool exact_dr = false;          ///< exact universal-joint equilibrium (MODEL.md §3)
  std::vector<double> L0;         ///< |B_i(p_des, R_des) - A_i| + |A_i - C_i|, m
  std::vector<StretchLaw> laws;   ///< each cable's law at its L0 (E_i S / L0_i for the linear law)
  /// The wrench residual of a converged pose, N and N m: kWrenchTolerance, or the round-off
  /// of the cables' forces (machine epsilon times the sum of E_i S) when that is larger.
  double wrench_tolerance = 0.0;
  std::vector<CableMount> mounts; ///< each cable's A, C and swivel axis
};

/// Wrench residual below which the equilibrium is converged, N and N m, for cables of
/// ordinary stiffness.
constexpr double kWrenchTolerance = 1e-7;

RigidProblem make_rigid_problem(const Robot& robot, const Vec3& p_des, const Mat3& R_des, bool exact_dr);

/// B_i = p + R b_i, m.
inline Vec3 attachment(const Robot& robot, int i, const Vec3& p, const Mat3& R) { return p + R * robot.anchor(i); }

/// Whether the residual is minus V's gradient (SR, none, exact DR), not only close to it
/// (the bisector DR: the force balance defines its equilibrium, MODEL.md §8).
inline bool residual_is_energy_gradient(const RigidProblem& problem) {
  return problem.exact_dr || !has_exact_equilibrium(*problem.robot);
}

/// L_TS of cable i (0-based) at (p, R): the standard model's length from its winch over A_i.
double standard_length(const Robot& robot, int i, const Vec3& p, const Mat3& R);

/// The standard length L_TS,i = |B_i - A_i| + |A_i - C_i| of every cable at (p, R), m
/// (MODEL.md §9; a point mass has B_i = p).
std::vector<double> standard_lengths(const Robot& robot, const Vec3& p, const Mat3& R);

/// The residual [F; R^T M] at (p, R_k exp([w]x)), double or Jet; false where a cable's
/// geometry breaks (the residual is then left unset).
template <typename T>
bool platform_wrench(const RigidProblem& problem, const Vec3T<T>& p, const Mat3& R_k, const Vec3T<T>& w,
                     Vec6T<T>* residual) {
  const Robot& robot = *problem.robot;
  const Eigen::Matrix<T, 3, 3> R = R_k.cast<T>() * rotation_exp<T>(w);
  const Vec3T<T> weight(T(0.0), T(0.0), T(-robot.platform_mass * robot.gravity));
  Vec3T<T> force = weight;
  Vec3T<T> moment = (R * robot.center_of_mass.cast<T>()).cross(weight);
  for (int i = 0; i < robot.cable_count(); ++i) {
    const auto k = static_cast<std::size_t>(i);
    const Vec3T<T> arm = R * robot.anchor(i).cast<T>();
    const CableGeometry<T> g = cable_geometry<T, GeometryOutputs::kLengths>(problem.mounts[k],
                                                                             robot.pulley_of(i), Vec3T<T>(p + arm),
                                                                             problem.exact_dr);
    if (!g.valid()) return false;
    const T stretch = g.L_TE - T(problem.L0[k]);
    if (!(value_of(stretch) > 0.0)) continue;
    const Vec3T<T> f = -problem.laws[k].tension(stretch) * g.u_E;
    force += f;
    moment += arm.cross(f);
  }
  residual->template head<3>() = force;
  residual->template tail<3>() = R.transpose() * moment;
  return true;
}

/// V = sum_i e_i((L_TE,i - L0_i)_+) + M g z_G (e_i the law's energy, k_i s^2 / 2 when linear) at (p, R_k exp([w]x)), J: minus its gradient
/// is the residual for SR, none and exact DR (for the bisector DR the two differ by ~1e-7 m).
/// False where a cable's geometry breaks.
template <typename T>
bool platform_energy(const RigidProblem& problem, const Vec3T<T>& p, const Mat3& R_k, const Vec3T<T>& w, T* energy) {
  const Robot& robot = *problem.robot;
  const Eigen::Matrix<T, 3, 3> R = R_k.cast<T>() * rotation_exp<T>(w);
  T v = T(robot.platform_mass * robot.gravity) * (p + R * robot.center_of_mass.cast<T>()).z();
  for (int i = 0; i < robot.cable_count(); ++i) {
    const auto k = static_cast<std::size_t>(i);
    const CableGeometry<T> g = cable_geometry<T, GeometryOutputs::kLengths>(
        problem.mounts[k], robot.pulley_of(i), Vec3T<T>(p + R * robot.anchor(i).cast<T>()),
        problem.exact_dr);
    if (!g.valid()) return false;
    const T stretch = g.L_TE - T(problem.L0[k]);
    if (value_of(stretch) > 0.0) v += problem.laws[k].energy(stretch);
  }
  *energy = v;
  return true;
}

/// V and its gradient d/d(p, w) at (p, R_k exp([w]x)) from the residual, where the residual
/// is minus V's gradient (SR, none, exact DR; not the bisector DR): R turns by
/// exp([J_r(w) dw]x) after itself, so dV/dp = -F and dV/dw = -J_r(w)^T (R^T M).
/// False where a cable's geometry breaks.
bool platform_energy_gradient(const RigidProblem& problem, const Vec3& p, const Mat3& R_k, const Vec3& w,
                              double* energy, Vec6* gradient);

/// The residual at (p, R) (w = 0) and its analytic Jacobian d/d(p, w) from each cable's
/// derivatives with respect to its attachment point (core/cable/cable_derivatives.hpp).
/// @pre the exact-DR option is off (its lever arm is a fixed point: use Jets there).
bool platform_wrench_with_jacobian(const RigidProblem& problem, const Vec3& p, const Mat3& R, Vec6* residual,
                                   Mat6* jacobian);

/// The same in two passes, for a solver that needs the Jacobian at only some of the points
/// it evaluates: the residual, keeping each cable's geometry in `cables`; then, from them, the
/// Jacobian (the same bits as the single pass these two replaced).
bool platform_wrench_keeping_cables(const RigidProblem& problem, const Vec3& p, const Mat3& R, Vec6* residual,
                                    std::vector<CableGeometry<double>>* cables);
Mat6 platform_wrench_jacobian(const RigidProblem& problem, const Vec3& p, const Mat3& R,
                              const std::vector<CableGeometry<double>>& cables);

/// What one cable pulling with f (f_body = R^T f, in the platform frame) at B = p + R b adds to
/// the wrench's Jacobian d[F; R^T M]/d(p, w) at w = 0 (derivation in docs/six_dof.md), with
/// K = -df/dB the cable's stiffness at its end: dB/dp = I and dB/dw = -R [b]x.
void add_cable_jacobian(const Mat3& K, const Mat3& R, const Vec3& b, const Vec3& f_body, Mat6* J);

/// Cables whose path at (p, R) is longer than their unstretched length (0 where geometry breaks).
int taut_cables(const RigidProblem& problem, const Vec3& p, const Mat3& R);

}  // namespace cdpr::core
