#pragma once
// IGM_S and IGM_E of one cable (MODEL.md §2-3, paper eqs. 2-5), templated on the scalar.
//
// Everything of cable i lies in its pulley plane: the vertical plane through A_i that
// contains P. The construction works in plane coordinates (s, z) relative to A_i, s along
// the horizontal unit vector u from A_i towards P, z vertical, and is lifted to 3-D at the end.
// The geometry of one cable does not depend on the others, so a model with all cables
// elastic at once can reuse it.

#include <cmath>

#include "core/robot.hpp"
#include "core/scalar.hpp"

namespace cdpr::core {

/// Why a cable's geometry cannot be built at a pose.
enum class GeometryStatus {
  kValid,
  kOnSwivelAxis,   ///< P on the vertical through A_i: the pulley plane is undefined
  kInsideSheave,   ///< P or C_i within r_p of the sheave centre H_i: no tangent line
};

/// IGM_E of one cable. Points in the base frame (m), angles in rad.
template <typename T>
struct CableGeometry {
  GeometryStatus status = GeometryStatus::kValid;
  T alpha{};    ///< swivel angle, eq. (4) sign convention: atan2(-u_y, u_x)
  T beta{};     ///< angle of h_i below the horizontal (DR; 0 for SR)
  T theta{};    ///< angle of H_i D_i from the pulley's x axis (towards P), in the plane
  T theta_K{};  ///< angle of H_i K_i, in the plane
  T gamma{};    ///< wrap angle, in (0, 2 pi)
  T l_E{};      ///< useful length |P - D_i|
  T l_d{};      ///< dead length |K_i - C_i|
  T L_TE{};     ///< total length l_E + l_d + gamma r_p, eq. (5)
  Vec3T<T> H, K, D;
  Vec3T<T> u_E;  ///< unit vector from D_i towards P
  bool valid() const { return status == GeometryStatus::kValid; }
};

/// Standard total length L_TS,i(p) = |p - A_i| + |A_i - C_i|, eq. (2).
template <typename T>
T standard_length(const Vec3& A, const Vec3& C, const Vec3T<T>& p) {
  using std::sqrt;
  const Vec3T<T> d = p - A.cast<T>();
  return sqrt(d.squaredNorm()) + (A - C).norm();
}

namespace detail {

/// Tangent angles from an external point Q (plane coordinates, relative to H): the wrap is
/// clockwise with travel direction t(theta) = (sin theta, -cos theta). Returns psi and delta
/// with theta = psi +- delta; false when Q is not outside the sheave.
template <typename T>
bool tangent_angles(const Vec2T<T>& v_HQ, double radius, T* psi, T* delta) {
  using std::acos;
  using std::atan2;
  using std::sqrt;
  const T d = sqrt(v_HQ.squaredNorm());
  if (!(value_of(d) > radius)) return false;
  *psi = atan2(v_HQ.y(), v_HQ.x());
  *delta = radius > 0.0 ? acos(T(radius) / d) : T(M_PI / 2);
  return true;
}

template <typename T>
Vec2T<T> unit_2d(const Vec2T<T>& v) {
  using std::sqrt;
  return v / sqrt(v.squaredNorm());
}

template <typename T>
Vec2T<T> on_circle(const Vec2T<T>& centre, double radius, const T& angle) {
  using std::cos;
  using std::sin;
  return centre + Vec2T<T>(radius * cos(angle), radius * sin(angle));
}

}  // namespace detail

/// IGM_E of cable (A, C) at platform position p, for the pulley design `pulley`.
/// `exact_dr` selects the exact universal-joint equilibrium (MODEL.md §3): the lever arm
/// bisects the actual cable directions K->C and D->P instead of the rays A->C and A->P.
/// Joint none (h = r_p = 0) gives the standard model: D = K = A.
template <typename T>
CableGeometry<T> cable_geometry(const Vec3& A, const Vec3& C, const PulleyDesign& pulley,
                                const Vec3T<T>& p, bool exact_dr = false) {
  using std::atan2;
  using std::sqrt;
  CableGeometry<T> g;
  const double h = pulley.joint == Joint::kNone ? 0.0 : pulley.lever_arm;
  const double r = pulley.joint == Joint::kNone ? 0.0 : pulley.radius;

  const Vec3T<T> p_AP = p - A.cast<T>();
  const T s_P = sqrt(p_AP.x() * p_AP.x() + p_AP.y() * p_AP.y());
  if (!(value_of(s_P) > 1e-12)) {
    g.status = GeometryStatus::kOnSwivelAxis;
    return g;
  }
  const T u_x = p_AP.x() / s_P;
  const T u_y = p_AP.y() / s_P;
  g.alpha = atan2(-u_y, u_x);

  const Vec2T<T> P(s_P, p_AP.z());
  const Vec2T<T> Cp(T(0.0), T(C.z() - A.z()));

  // Pulley centre H in the plane.
  Vec2T<T> H(T(h), T(0.0));
  if (pulley.joint == Joint::kDR) {
    // The paper's equilibrium: H on the bisector of the angle phi between A->C and A->P.
    const Vec2T<T> b = detail::unit_2d<T>(Vec2T<T>(T(0.0), T(-1.0)) + detail::unit_2d<T>(P));
    H = h * b;
  }

  T psi_P, delta_P, psi_C, delta_C;
  auto tangents = [&]() {
    return detail::tangent_angles<T>(P - H, r, &psi_P, &delta_P) &&
           detail::tangent_angles<T>(Cp - H, r, &psi_C, &delta_C);
  };
  if (!tangents()) {
    g.status = GeometryStatus::kInsideSheave;
    return g;
  }
  // D: (P - D).t > 0 holds for theta = psi_P + delta_P; K: (K - C).t > 0 for psi_C - delta_C.
  g.theta = psi_P + delta_P;
  g.theta_K = psi_C - delta_C;

  if (pulley.joint == Joint::kDR && exact_dr) {
    // Fixed point: H = h * unit(unit(C - K) + unit(P - D)); a contraction (the tangent points
    // move far less than H), converged to round-off, which also converges Jet derivatives.
    constexpr int kMaxExactIterations = 100;
    for (int it = 0; it < kMaxExactIterations; ++it) {
      const Vec2T<T> D = detail::on_circle<T>(H, r, g.theta);
      const Vec2T<T> K = detail::on_circle<T>(H, r, g.theta_K);
      const Vec2T<T> b =
          detail::unit_2d<T>(detail::unit_2d<T>(Cp - K) + detail::unit_2d<T>(P - D));
      const Vec2T<T> H_next = h * b;
      const double change = std::hypot(value_of(H_next.x()) - value_of(H.x()),
                                       value_of(H_next.y()) - value_of(H.y()));
      H = H_next;
      if (!tangents()) {
        g.status = GeometryStatus::kInsideSheave;
        return g;
      }
      g.theta = psi_P + delta_P;
      g.theta_K = psi_C - delta_C;
      if (change < 1e-15) break;
    }
  }
  g.beta = atan2(H.y(), H.x());
  if (pulley.joint != Joint::kDR) g.beta = T(0.0);

  // Wrap angle in (0, 2 pi): shift by whole turns only, so derivatives are untouched.
  g.gamma = g.theta_K - g.theta;
  const double two_pi = 2.0 * M_PI;
  while (value_of(g.gamma) <= 0.0) g.gamma += T(two_pi);
  while (value_of(g.gamma) >= two_pi) g.gamma -= T(two_pi);

  const Vec2T<T> D = detail::on_circle<T>(H, r, g.theta);
  const Vec2T<T> K = detail::on_circle<T>(H, r, g.theta_K);
  const Vec2T<T> v_DP = P - D;
  g.l_E = sqrt(v_DP.squaredNorm());
  g.l_d = sqrt((K - Cp).squaredNorm());
  g.L_TE = g.l_E + g.l_d + g.gamma * r;

  // Lift (s, z) to 3-D: X = A + s u + z e_z.
  auto lift = [&](const Vec2T<T>& q) {
    return Vec3T<T>(A.x() + q.x() * u_x, A.y() + q.x() * u_y, A.z() + q.y());
  };
  g.H = lift(H);
  g.D = lift(D);
  g.K = lift(K);
  g.u_E = Vec3T<T>(v_DP.x() * u_x, v_DP.x() * u_y, v_DP.y()) / g.l_E;
  return g;
}

}  // namespace cdpr::core
