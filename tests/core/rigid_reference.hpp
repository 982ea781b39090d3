// Independent reference for the rigid-platform elastic equilibrium of MODEL.md §3, §8, §9.
//
// Used by the tests to cross-check the project's own six-DOF solver. On purpose it shares
// nothing with core/ (only Eigen and the standard library) and it is formulated differently:
// the equilibrium is found by minimising the potential energy
//   V(p, R) = Σ_i E_i S (L_TE,i − L0_i)₊² / (2 L0_i) + M g z_G
// with a damped Newton method whose gradient and Hessian are central finite differences of
// V's terms, never the force balance (the tests check the balance afterwards, from the
// tensions and the cable directions, so that the two formulations check each other).
//
// API (namespace cdpr::test::rigid_reference):
//   rotation_rpy(roll, pitch, yaw), orientation_error(R_des, R), exp_so3(ω)
//   cable_geometry(cable, B), total_length(cable, B), standard_length(cable, B)
//   controller_lengths(robot, pose_des), energy(robot, L0, p, R), tensions(robot, L0, pose)
//   wrench_residual(robot, L0, pose), gradient(robot, L0, pose), hessian(robot, L0, pose)
//   solve(robot, pose_des[, start][, settings]) -> Equilibrium
//   cogiro(joint), cdpr4_point_mass(joint, h, r_p), cdpr3_point_mass(joint, h, r_p)
//
// Accuracy (measured on CoGiRo, rigid_reference_test.cpp): |∇V| ~1e-8 N, N·m at the end, the
// direct force and moment balance ~1e-8, the minimum the same to ~1e-13 m / rad from starts
// 10 cm away; 3-5 Newton steps, ~1.3 ms per solve with SR pulleys, ~0.3 ms with none.
//
// Readings taken where MODEL.md leaves room:
//   * Joint::none ignores h and r_p and is the standard model, L = |B − A| + |A − C|.
//   * An inaccessible cable (B on the swivel axis of an SR pulley, B or C on or inside the
//     sheave) has a NaN length, hence a NaN energy, which the line search never accepts.
//   * Rotation coordinates are local, R = R_k exp([ω]×) with ω in the platform frame; the
//     reported Hessian (and its smallest eigenvalue) is in the coordinates (δp, ω), SI units.
//
// Deterministic: no randomness, no threads, fixed iteration order.
#pragma once

#include <Eigen/Dense>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <limits>
#include <vector>

namespace cdpr::test::rigid_reference {

using Vec2 = Eigen::Vector2d;
using Vec3 = Eigen::Vector3d;
using Mat3 = Eigen::Matrix3d;
using Vec6 = Eigen::Matrix<double, 6, 1>;
using Mat6 = Eigen::Matrix<double, 6, 6>;

constexpr double kPi = 3.14159265358979323846;
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

enum class Joint { none, sr };

struct Cable {
  Vec3 A = Vec3::Zero();  // pulley swivel point (the standard model's fixed exit point)
  Vec3 C = Vec3::Zero();  // winch exit point, on the vertical below A
  Vec3 b = Vec3::Zero();  // anchor on the platform, platform frame
  Joint joint = Joint::sr;
  double h = 0.1;         // SR lever arm (m)
  double r_p = 0.0665;    // sheave radius (m)
  double E = 110e9;       // Young's modulus (Pa)
};

struct Robot {
  std::vector<Cable> cables;
  double d_c = 6e-3;       // cable diameter (m)
  double M = 100.0;        // platform mass (kg)
  double g = 9.81;         // gravity (m/s²)
  Vec3 c = Vec3::Zero();   // centre of mass, platform frame
};

struct Pose {
  Vec3 p = Vec3::Zero();
  Mat3 R = Mat3::Identity();
};

// ---------------------------------------------------------------- rotations

// R = Rz(yaw) Ry(pitch) Rx(roll): about the base's fixed x, then y, then z (MODEL.md §9).
inline Mat3 rotation_rpy(double roll, double pitch, double yaw) {
  return (Eigen::AngleAxisd(yaw, Vec3::UnitZ()) * Eigen::AngleAxisd(pitch, Vec3::UnitY()) *
          Eigen::AngleAxisd(roll, Vec3::UnitX()))
      .toRotationMatrix();
}

// exp([ω]×), the rotation by |ω| about ω.
inline Mat3 exp_so3(const Vec3& w) {
  const double angle = w.norm();
  if (angle == 0.0) return Mat3::Identity();
  return Eigen::AngleAxisd(angle, w / angle).toRotationMatrix();
}

// Angle of R_desᵀ R in [0, π]. Through the quaternion and atan2 rather than acos of the
// trace, so that angles of 1e-9 rad are not lost to rounding.
inline double orientation_error(const Mat3& R_des, const Mat3& R) {
  const Eigen::Quaterniond q(Mat3(R_des.transpose() * R));
  return 2.0 * std::atan2(q.vec().norm(), std::abs(q.w()));
}

// ---------------------------------------------------------------- one cable (MODEL.md §3)

inline Vec3 anchor(const Cable& cable, const Pose& pose) { return pose.p + pose.R * cable.b; }

// Point of the sheave (centre H, radius r) at angle θ, in pulley-plane coordinates (s, z).
inline Vec2 sheave_point(const Vec2& H, double r, double theta) {
  return H + r * Vec2(std::cos(theta), std::sin(theta));
}

// Travel direction of the cable at angle θ: the wrap is clockwise in the (s, z) plane.
inline Vec2 travel(double theta) { return Vec2(std::sin(theta), -std::cos(theta)); }

// Angle of the tangent point from the external point Q: of θ = ψ ± δ, the one where the cable
// moves away from the sheave towards Q (leaving = true, D: (Q − T)·t > 0) or arrives at
// the sheave from Q (leaving = false, K: (T − Q)·t > 0). The larger score is kept, so that
// exactly one candidate is chosen even when rounding puts both near zero. NaN if Q is on or
// inside the sheave.
inline double tangent_angle(const Vec2& H, double r, const Vec2& Q, bool leaving) {
  const Vec2 v = Q - H;
  const double d = v.norm();
  if (!(d > r)) return kNaN;
  const double psi = std::atan2(v.y(), v.x());
  const double delta = std::acos(r / d);
  const double sign = leaving ? 1.0 : -1.0;
  double best = kNaN;
  double best_score = -std::numeric_limits<double>::infinity();
  for (const double theta : {psi + delta, psi - delta}) {
    const double score = sign * (Q - sheave_point(H, r, theta)).dot(travel(theta));
    if (score > best_score) {
      best_score = score;
      best = theta;
    }
  }
  return best;
}

struct CableGeometry {
  bool valid = false;
  double length = kNaN;        // L_TE = |B − D| + |K − C| + γ r_p
  Vec3 D = Vec3::Constant(kNaN);  // tangent point towards B, base frame (A for joint none)
  double wrap = kNaN;          // γ (rad); 0 for joint none
};

// MODEL.md §3 with P replaced by B: pulley plane through A containing B, coordinates (s, z)
// relative to A, sheave centre H = (h, 0) for SR.
inline CableGeometry cable_geometry(const Cable& cable, const Vec3& B) {
  CableGeometry out;
  const Vec3 AB = B - cable.A;
  if (cable.joint == Joint::none) {
    out = {true, AB.norm() + (cable.A - cable.C).norm(), cable.A, 0.0};
    return out;
  }
  const double s = AB.head<2>().norm();
  if (!(s > 0.0)) return out;  // B on the swivel axis: no pulley plane, not accessible
  const Vec3 u(AB.x() / s, AB.y() / s, 0.0);
  const Vec2 Bq(s, AB.z());
  const Vec2 Cq(0.0, cable.C.z() - cable.A.z());
  const Vec2 H(cable.h, 0.0);
  const double theta_D = tangent_angle(H, cable.r_p, Bq, true);
  const double theta_K = tangent_angle(H, cable.r_p, Cq, false);
  if (std::isnan(theta_D) || std::isnan(theta_K)) return out;
  const Vec2 D = sheave_point(H, cable.r_p, theta_D);
  const Vec2 K = sheave_point(H, cable.r_p, theta_K);
  double gamma = std::fmod(theta_K - theta_D, 2.0 * kPi);  // (θ_K − θ_D) mod 2π
  if (gamma < 0.0) gamma += 2.0 * kPi;
  out.valid = true;
  out.length = (Bq - D).norm() + (K - Cq).norm() + gamma * cable.r_p;
  out.D = cable.A + D.x() * u + D.y() * Vec3::UnitZ();
  out.wrap = gamma;
  return out;
}

// L_TE of one cable attached at B (NaN if not accessible).
inline double total_length(const Cable& cable, const Vec3& B) {
  return cable_geometry(cable, B).length;
}

// The standard model: |B − A| + |A − C| (what the controller pays out).
inline double standard_length(const Cable& cable, const Vec3& B) {
  return (B - cable.A).norm() + (cable.A - cable.C).norm();
}

// ---------------------------------------------------------------- robot, energy, statics

inline double section(const Robot& robot) { return kPi * robot.d_c * robot.d_c / 4.0; }

// L0_i = |B_i(p_des, R_des) − A_i| + |A_i − C_i|.
inline std::vector<double> controller_lengths(const Robot& robot, const Pose& pose_des) {
  std::vector<double> L0;
  for (const Cable& cable : robot.cables) L0.push_back(standard_length(cable, anchor(cable, pose_des)));
  return L0;
}

// E_i S (L − L0)₊² / (2 L0): zero when slack, the cable cannot push.
inline double cable_energy(const Robot& robot, const Cable& cable, double L0, const Pose& pose) {
  const double L = total_length(cable, anchor(cable, pose));
  if (std::isnan(L)) return kNaN;
  const double stretch = std::max(0.0, L - L0);
  return cable.E * section(robot) * stretch * stretch / (2.0 * L0);
}

inline double gravity_energy(const Robot& robot, const Pose& pose) {
  return robot.M * robot.g * (pose.p + pose.R * robot.c).z();
}

inline double energy(const Robot& robot, const std::vector<double>& L0, const Vec3& p, const Mat3& R) {
  const Pose pose{p, R};
  double V = gravity_energy(robot, pose);
  for (std::size_t i = 0; i < robot.cables.size(); ++i) V += cable_energy(robot, robot.cables[i], L0[i], pose);
  return V;
}

// t_i = E_i S max(0, L_TE,i − L0_i) / L0_i (NaN if the cable is not accessible).
inline std::vector<double> tensions(const Robot& robot, const std::vector<double>& L0, const Pose& pose) {
  std::vector<double> t;
  for (std::size_t i = 0; i < robot.cables.size(); ++i) {
    const Cable& cable = robot.cables[i];
    const double L = total_length(cable, anchor(cable, pose));
    t.push_back(cable.E * section(robot) * std::max(0.0, L - L0[i]) / L0[i]);
    if (std::isnan(L)) t.back() = kNaN;
  }
  return t;
}

// Net wrench on the platform, directly from the tensions and the cable directions (not from
// V): (Σ f_i + W, Σ (R b_i) × f_i + (R c) × W), moments about P, f_i = −t_i u_i with u_i the
// unit vector from D_i towards B_i, W = (0, 0, −M g). Zero at an equilibrium (MODEL.md §9).
inline Vec6 wrench_residual(const Robot& robot, const std::vector<double>& L0, const Pose& pose) {
  const Vec3 W(0.0, 0.0, -robot.M * robot.g);
  Vec3 force = W;
  Vec3 moment = (pose.R * robot.c).cross(W);
  const std::vector<double> t = tensions(robot, L0, pose);
  for (std::size_t i = 0; i < robot.cables.size(); ++i) {
    const Cable& cable = robot.cables[i];
    const Vec3 B = anchor(cable, pose);
    const Vec3 f = -t[i] * (B - cable_geometry(cable, B).D).normalized();
    force += f;
    moment += (pose.R * cable.b).cross(f);
  }
  Vec6 out;
  out << force, moment;
  return out;
}

// ---------------------------------------------------------------- finite differences

namespace detail {

// The pose at local coordinates x = (δp, ω) around base: (p + δp, R exp([ω]×)).
inline Pose moved(const Pose& base, const Vec6& x) {
  return {base.p + x.head<3>(), base.R * exp_so3(x.tail<3>())};
}

// Largest steps (m, rad). Gradient: 4th-order central stencil, truncation ~h⁴ f⁽⁵⁾/30
// (~1e-8 N·m at 5e-4 rad with 1 m lever arms) and rounding ~1.5 δV/h (~1e-8 N), both far
// below the 1e-6 target. Hessian: 2nd-order stencil, rounding ~δV/h² ~1e-3 N/m at 1e-4
// against stiffnesses of 1e2..1e6 N/m; it only steers Newton and the stability check.
constexpr double kGradientStep = 5e-4;
constexpr double kHessianStep = 1e-4;
constexpr double kMinStep = 1e-12;  // for a cable exactly at its switch (|L − L0| → 0)

// A cable's energy is only C¹ where it goes slack, and a stencil straddling that switch is
// off by up to ~E S h / (6 L0) (25 N for CoGiRo at h = 5e-4, 2.5e7 N with E × 1e6). A
// coordinate step h moves B_i by at most lever·h (lever = max(1 m, |b_i|)), so a
// step of 0.25 |L − L0| / lever keeps every stencil point (reach ≤ 2h) on one side. The
// rounding of V_i then scales like its tension, i.e. like |L − L0| too, so the derivative's
// rounding error stays ~eps E S whatever the stretch.
inline double kink_safe_step(double stretch, double lever, double h_max) {
  return std::clamp(0.25 * std::abs(stretch) / lever, kMinStep, h_max);
}

struct Derivatives {
  Vec6 g = Vec6::Zero();
  Mat6 H = Mat6::Zero();
};

// Adds the central-difference gradient (step hg, 4th order) and Hessian (step hh) of f at 0.
template <class F>
void add_derivatives(const F& f, double hg, double hh, Derivatives& out) {
  const double f0 = f(Vec6::Zero());
  for (int j = 0; j < 6; ++j) {
    const Vec6 e = Vec6::Unit(j);
    // Differences first: a coordinate V does not depend on (ω for a point mass) gives 0 exactly.
    out.g(j) += (8.0 * (f(hg * e) - f(-hg * e)) - (f(2.0 * hg * e) - f(-2.0 * hg * e))) / (12.0 * hg);
    out.H(j, j) += ((f(hh * e) - f0) + (f(-hh * e) - f0)) / (hh * hh);
    for (int k = j + 1; k < 6; ++k) {
      const Vec6 a = hh * (e + Vec6::Unit(k));
      const Vec6 b = hh * (e - Vec6::Unit(k));
      const double Hjk = ((f(a) - f(b)) - (f(-b) - f(-a))) / (4.0 * hh * hh);
      out.H(j, k) += Hjk;
      out.H(k, j) += Hjk;
    }
  }
}

// Gradient and Hessian of V in the local coordinates (δp, ω) at pose, term by term so that
// each cable gets its own kink-safe steps (the derivative of a sum is the sum of derivatives).
inline Derivatives derivatives(const Robot& robot, const std::vector<double>& L0, const Pose& pose) {
  Derivatives out;
  const auto gravity = [&](const Vec6& x) { return gravity_energy(robot, moved(pose, x)); };
  add_derivatives(gravity, kGradientStep, kHessianStep, out);
  for (std::size_t i = 0; i < robot.cables.size(); ++i) {
    const Cable& cable = robot.cables[i];
    const double stretch = total_length(cable, anchor(cable, pose)) - L0[i];
    const double lever = std::max(1.0, cable.b.norm());
    const auto term = [&](const Vec6& x) { return cable_energy(robot, cable, L0[i], moved(pose, x)); };
    add_derivatives(term, kink_safe_step(stretch, lever, kGradientStep),
                    kink_safe_step(stretch, lever, kHessianStep), out);
  }
  return out;
}

}  // namespace detail

// ∇V at pose in the local coordinates (δp, ω): (N, N·m). Equals −(force, Rᵀ moment) of
// wrench_residual when the geometry is right (∂L_TE/∂B = u, the D → B direction).
inline Vec6 gradient(const Robot& robot, const std::vector<double>& L0, const Pose& pose) {
  return detail::derivatives(robot, L0, pose).g;
}

inline Mat6 hessian(const Robot& robot, const std::vector<double>& L0, const Pose& pose) {
  return detail::derivatives(robot, L0, pose).H;
}

// ---------------------------------------------------------------- the solver

struct SolveSettings {
  double gradient_tolerance = 1e-6;  // |∇V|₂ (N and N·m), raised to the rounding floor if above
  double step_tolerance = 1e-11;     // |Newton step|₂ (m and rad)
  int max_iterations = 200;
};

struct Equilibrium {
  Pose pose;
  std::vector<double> L0;        // the controller's unstretched lengths
  std::vector<double> tensions;  // at pose (N)
  int iterations = 0;            // Newton steps taken (including the final polishing one)
  bool converged = false;
  double gradient_norm = kNaN;   // |∇V|₂ at pose
  double gradient_tolerance = kNaN;  // the tolerance actually used
  double last_step = kNaN;       // |Newton step|₂ proposed at the last convergence test
  double min_hessian_eigenvalue = kNaN;  // of the FD Hessian at pose, coordinates (δp, ω)
};

namespace detail {

// How far V can be trusted: each L_TE carries a rounding of a few eps·L, worth t·eps·L of
// energy, and the gravity term a few eps·M g |z_G|.
inline double energy_rounding(const Robot& robot, const std::vector<double>& L0, const Pose& pose) {
  const std::vector<double> t = tensions(robot, L0, pose);
  double sum = std::abs(gravity_energy(robot, pose)) + robot.M * robot.g * robot.c.norm();
  for (std::size_t i = 0; i < t.size(); ++i) sum += t[i] * (L0[i] + 1.0);
  return 64.0 * std::numeric_limits<double>::epsilon() * sum;
}

// The gradient cannot be known better than ~eps E S per cable (see kink_safe_step): with
// E → ∞ the 1e-6 N target is below the rounding, so the tolerance is raised to 100 times
// that floor when it is larger (eight 6 mm cables at 110 GPa: 5.5e-7 N, the 1e-6 target
// stands; at 1e6 × 110 GPa: 0.55 N, i.e. ~1e-12 m against their stiffness).
inline double gradient_floor(const Robot& robot) {
  double sum = 0.0;
  for (const Cable& cable : robot.cables) sum += cable.E * section(robot);
  return 100.0 * std::numeric_limits<double>::epsilon() * sum;
}

// −(H + λI)⁻¹ g, λ raised from 0 by decades (from 1e-10 of the largest stiffness, at least
// 1 N/m) until H + λI is positive definite and the direction goes down V.
inline Vec6 regularised_newton(const Mat6& H_in, const Vec6& g) {
  const Mat6 H = 0.5 * (H_in + H_in.transpose());
  const double scale = std::max(H.diagonal().cwiseAbs().maxCoeff(), 1.0);
  double lambda = 0.0;
  for (int k = 0; k < 40; ++k) {
    const Eigen::LLT<Mat6> llt(H + lambda * Mat6::Identity());
    if (llt.info() == Eigen::Success) {
      const Vec6 d = llt.solve(-g);
      if (d.allFinite() && d.dot(g) <= 0.0) return d;
    }
    lambda = lambda == 0.0 ? 1e-10 * scale : 10.0 * lambda;
  }
  return -g / scale;  // steepest descent, scaled by the stiffest coordinate
}

// Largest move per iteration (m in δp, rad in ω): far from the minimum (every cable slack,
// V linear) the model is unbounded, and the geometry changes over metres anyway.
constexpr double kMaxMove = 0.1;

// The regularised Newton direction, so that it always goes down V even far from a minimum,
// capped at kMaxMove per coordinate.
inline Vec6 damped_newton_direction(const Mat6& H, const Vec6& g) {
  const Vec6 d = regularised_newton(H, g);
  const double largest = d.cwiseAbs().maxCoeff();
  return largest > kMaxMove ? Vec6(d * (kMaxMove / largest)) : d;
}

// Backtracking on V: the first α = 1, 1/2, 1/4, ... with V(α d) ≤ V(0) + 1e-4 α gᵀd + δV
// (Armijo, plus the rounding δV of V, without which the last, tiny Newton steps would be
// refused on rounding noise). V therefore never goes up by more than its own rounding.
// Returns α d, or an empty (zero-size) vector if no step is accepted.
inline Eigen::VectorXd line_search(const Robot& robot, const std::vector<double>& L0, const Pose& pose,
                                   const Vec6& g, const Vec6& d) {
  const auto V = [&](const Vec6& x) {
    const Pose q = moved(pose, x);
    return energy(robot, L0, q.p, q.R);
  };
  const double V0 = V(Vec6::Zero());
  const double slack = energy_rounding(robot, L0, pose);
  double alpha = 1.0;
  for (int k = 0; k < 60; ++k, alpha *= 0.5) {
    const double Va = V(alpha * d);
    if (!std::isnan(Va) && Va <= V0 + 1e-4 * alpha * g.dot(d) + slack) return Eigen::VectorXd(alpha * d);
  }
  return Eigen::VectorXd();
}

// The pose after a step, R re-orthonormalised through the quaternion so that the products
// R_k exp(ω) stay rotations; untouched when ω = 0 (a point mass keeps R_des exactly).
inline Pose stepped(const Pose& pose, const Vec6& step) {
  Pose out = moved(pose, step);
  if (step.tail<3>().isZero(0.0)) return out;
  out.R = Eigen::Quaterniond(out.R).normalized().toRotationMatrix();
  return out;
}

// Once converged, one more Newton step (below step_tolerance, so the pose moves by less than
// 1e-11, and V by less than its rounding: no line search) takes |∇V| from just under the
// tolerance down to its rounding floor; kept only if it lowers |∇V|.
inline bool polish(const Robot& robot, const Vec6& d, Derivatives& der, Equilibrium& out) {
  const Pose candidate = stepped(out.pose, d);
  const Derivatives next = derivatives(robot, out.L0, candidate);
  if (!next.g.allFinite() || !next.H.allFinite() || !(next.g.norm() < der.g.norm())) return false;
  out.pose = candidate;
  der = next;
  return true;
}

inline void finish(const Robot& robot, const Derivatives& der, Equilibrium& out) {
  out.tensions = tensions(robot, out.L0, out.pose);
  out.gradient_norm = der.g.norm();
  const Eigen::SelfAdjointEigenSolver<Mat6> eig(0.5 * (der.H + der.H.transpose()), Eigen::EigenvaluesOnly);
  out.min_hessian_eigenvalue = eig.eigenvalues().minCoeff();
}

}  // namespace detail

namespace detail {

// Damped Newton in local coordinates (δp, ω), R ← R exp([ω]×), with a line search on V;
// converged when |∇V| < tolerance and the proposed Newton step < step_tolerance.
inline Equilibrium newton(const Robot& robot, const std::vector<double>& L0, const Pose& start,
                          const SolveSettings& settings) {
  Equilibrium out;
  out.L0 = L0;
  out.pose = start;
  out.gradient_tolerance = std::max(settings.gradient_tolerance, gradient_floor(robot));
  Derivatives der;
  for (out.iterations = 0;; ++out.iterations) {
    der = derivatives(robot, out.L0, out.pose);
    if (!der.g.allFinite() || !der.H.allFinite()) break;
    const Vec6 d = damped_newton_direction(der.H, der.g);
    out.last_step = d.norm();
    if (der.g.norm() < out.gradient_tolerance && out.last_step < settings.step_tolerance) {
      out.converged = true;
      if (polish(robot, d, der, out)) ++out.iterations;
      break;
    }
    if (out.iterations >= settings.max_iterations) break;
    const Eigen::VectorXd step = line_search(robot, out.L0, out.pose, der.g, d);
    if (step.size() == 0) break;
    out.pose = stepped(out.pose, Vec6(step));
  }
  finish(robot, der, out);
  return out;
}

// Largest cable stiffness E S / L0 (N/m) Newton is started with. Much stiffer cables
// (E × 1e6 makes 3e11 N/m) turn V into a penalty function: from a start centimetres away,
// Newton then crawls along the nearly inextensible cables (hundreds of iterations, measured).
// 1e7 N/m is ~30 times CoGiRo's 6 mm steel cables, which therefore need no continuation.
constexpr double kContinuationStiffness = 1e7;

// The factor on every E_i of the first continuation stage (1 when none is needed).
inline double continuation_start(const Robot& robot, const std::vector<double>& L0) {
  double stiffest = 0.0;
  for (std::size_t i = 0; i < L0.size(); ++i)
    stiffest = std::max(stiffest, robot.cables[i].E * section(robot) / L0[i]);
  return std::min(1.0, kContinuationStiffness / stiffest);
}

}  // namespace detail

// Minimum of V from start, the winches paying out the standard lengths at pose_des (L0).
// Stiff cables are reached by continuation: Newton at E_i scaled down to kContinuation-
// Stiffness, then E_i × 100 per stage, each stage started at the last one's minimum, the last
// stage at the true E_i (every stage converges in 2-7 iterations; iterations counts them all).
inline Equilibrium solve(const Robot& robot, const Pose& pose_des, const Pose& start,
                         const SolveSettings& settings = {}) {
  const std::vector<double> L0 = controller_lengths(robot, pose_des);
  Pose pose = start;
  int iterations = 0;
  for (double factor = detail::continuation_start(robot, L0); factor < 1.0; factor *= 100.0) {
    Robot softer = robot;
    for (Cable& cable : softer.cables) cable.E *= factor;
    const Equilibrium stage = detail::newton(softer, L0, pose, settings);
    iterations += stage.iterations;
    if (stage.converged) pose = stage.pose;
  }
  Equilibrium out = detail::newton(robot, L0, pose, settings);
  out.iterations += iterations;
  return out;
}

// Started at the desired pose.
inline Equilibrium solve(const Robot& robot, const Pose& pose_des, const SolveSettings& settings = {}) {
  return solve(robot, pose_des, pose_des, settings);
}

// ---------------------------------------------------------------- presets

// CoGiRo (8 cables, suspended): exit points, platform anchors, winches below the exit points,
// M = 100 kg, G at (0, 0, 0.5) in the platform frame, E = 110 GPa, d_c = 6 mm, pulleys
// h = 0.1 m, r_p = 0.0665 m (SR) or the standard model (none).
inline Robot cogiro(Joint joint = Joint::sr) {
  const double A[8][3] = {{-7.175, -5.244, 5.462}, {-7.316, -5.103, 5.472}, {-7.303, 5.236, 5.476},
                          {-7.161, 5.373, 5.485},  {7.182, 5.348, 5.488},   {7.323, 5.206, 5.499},
                          {7.302, -5.133, 5.489},  {7.161, -5.270, 5.497}};
  const double b[8][3] = {{0.503, -0.493, 0.0},   {-0.510, 0.351, 0.998}, {-0.503, -0.270, 0.0},
                          {0.496, 0.356, 1.000},  {-0.503, 0.493, 0.0},   {0.500, -0.340, 0.999},
                          {0.502, 0.275, 0.0},    {-0.505, -0.346, 0.998}};
  Robot robot;
  robot.d_c = 6e-3;
  robot.M = 100.0;
  robot.g = 9.81;
  robot.c = Vec3(0.0, 0.0, 0.5);
  for (int i = 0; i < 8; ++i) {
    Cable cable;
    cable.A = Vec3(A[i][0], A[i][1], A[i][2]);
    cable.C = Vec3(A[i][0], A[i][1], 0.0);
    cable.b = Vec3(b[i][0], b[i][1], b[i][2]);
    cable.joint = joint;
    cable.h = 0.1;
    cable.r_p = 0.0665;
    cable.E = 110e9;
    robot.cables.push_back(cable);
  }
  return robot;
}

// CDPR4 of MODEL.md §1 as a rigid robot with every b_i = 0 (a point mass at P): Table 1's
// M = 300 kg, E = 102.2 GPa, d_c = 4 mm, the given pulley design.
inline Robot cdpr4_point_mass(Joint joint, double h, double r_p) {
  const double A[4][2] = {{-2.5, -2.5}, {2.5, -2.5}, {2.5, 2.5}, {-2.5, 2.5}};
  Robot robot;
  robot.d_c = 4e-3;
  robot.M = 300.0;
  robot.g = 9.81;
  for (const auto& a : A) {
    Cable cable;
    cable.A = Vec3(a[0], a[1], 5.0);
    cable.C = Vec3(a[0], a[1], 0.0);
    cable.joint = joint;
    cable.h = h;
    cable.r_p = r_p;
    cable.E = 102.2e9;
    robot.cables.push_back(cable);
  }
  return robot;
}

// CDPR3 of MODEL.md §1 as a rigid robot with every b_i = 0: A_i at polar angles 210°, 330°,
// 90°, radius 5/√3, height 5 m; Table 1's M, E, d_c; the given pulley design.
inline Robot cdpr3_point_mass(Joint joint, double h, double r_p) {
  Robot robot = cdpr4_point_mass(joint, h, r_p);
  robot.cables.resize(3);
  const double radius = 5.0 / std::sqrt(3.0);
  const double angles[3] = {210.0, 330.0, 90.0};
  for (int i = 0; i < 3; ++i) {
    const double a = angles[i] * kPi / 180.0;
    robot.cables[i].A = Vec3(radius * std::cos(a), radius * std::sin(a), 5.0);
    robot.cables[i].C = Vec3(robot.cables[i].A.x(), robot.cables[i].A.y(), 0.0);
  }
  return robot;
}

}  // namespace cdpr::test::rigid_reference
