#pragma once
// IGM_S and IGM_E of one cable (MODEL.md §2-3, paper eqs. 2-5), templated on the scalar.
//
// Everything of cable i lies in its pulley plane: the vertical plane through A_i that
// contains P (the plane through the swivel axis, for a pulley on another axis: the CableMount
// overloads at the end, MODEL.md §11). The construction works in plane coordinates (s, z) relative to A_i, s along
// the horizontal unit vector u from A_i towards P, z vertical, and is lifted to 3-D at the end.
// The geometry of one cable does not depend on the others, so a model with all cables
// elastic at once can reuse it.

#include <cmath>

#include "core/cable/cable_mount.hpp"
#include "core/cable/pulley.hpp"
#include "core/math/scalar.hpp"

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

template <typename T>
Vec2T<T> unit_2d(const Vec2T<T>& v) {
  using std::sqrt;
  return v / sqrt(v.squaredNorm());
}

/// Unit radial vectors of the two tangent points seen from an external point Q (v_HQ =
/// Q - H, plane coordinates): at angles psi +- delta with psi = atan2(v), delta =
/// acos(r/|v|), written without trigonometry as c w +- s w_perp. The wrap is clockwise with
/// travel direction t(theta) = (sin theta, -cos theta): D (towards P) takes the + sign,
/// K (from C) the - sign (MODEL.md §3). Returns false when Q is not outside the sheave.
template <typename T>
bool tangent_radial(const Vec2T<T>& v_HQ, double radius, double sign, Vec2T<T>* e) {
  using std::sqrt;
  const T d = sqrt(v_HQ.squaredNorm());
  if (!(value_of(d) > radius)) return false;
  const Vec2T<T> w = v_HQ / d;
  const T c = T(radius) / d;
  const T s = sqrt(T(1.0) - c * c);
  *e = c * w + sign * s * Vec2T<T>(-w.y(), w.x());
  return true;
}

/// The wrap angle from e_D to e_K, (theta_K - theta_D) mod 2 pi, in (0, 2 pi]: the sheave's
/// clockwise travel from the cable's leaving point D back to its arriving point K.
template <typename T>
T wrap_angle(const Vec2T<T>& e_D, const Vec2T<T>& e_K) {
  using std::atan2;
  T gamma = atan2(e_D.x() * e_K.y() - e_D.y() * e_K.x(), e_D.dot(e_K));
  if (value_of(gamma) <= 0.0) gamma += T(2.0 * M_PI);
  return gamma;
}

}  // namespace detail

/// Which outputs to build: the solver needs lengths and directions only.
enum class GeometryOutputs { kAll, kLengths };

namespace detail {

/// The sheave of one cable in its pulley plane: centre H and the unit radial vectors of the
/// tangent points D (towards P) and K (from C).
template <typename T>
struct PlaneSheave {
  Vec2T<T> H, e_D, e_K;
  /// Places the tangent points for the current H; false when P or C is inside the sheave.
  bool tangents(const Vec2T<T>& P, const Vec2T<T>& Cp, double r) {
    return tangent_radial<T>(P - H, r, +1.0, &e_D) && tangent_radial<T>(Cp - H, r, -1.0, &e_K);
  }
};

/// The exact universal-joint equilibrium (MODEL.md §3): the fixed point
/// H = h * unit(unit(C - K) + unit(P - D)); a contraction (the tangent points move far less
/// than H), converged to round-off, which also converges Jet derivatives.
/// Returns false when a tangent construction fails on the way.
template <typename T>
bool solve_exact_lever_arm(const Vec2T<T>& P, const Vec2T<T>& Cp, double h, double r, PlaneSheave<T>* sheave) {
  constexpr int kMaxExactIterations = 100;
  for (int it = 0; it < kMaxExactIterations; ++it) {
    const Vec2T<T>& H = sheave->H;
    const Vec2T<T> H_next = h * unit_2d<T>(unit_2d<T>(Cp - (H + r * sheave->e_K)) + unit_2d<T>(P - (H + r * sheave->e_D)));
    const double change = std::hypot(value_of(H_next.x()) - value_of(H.x()), value_of(H_next.y()) - value_of(H.y()));
    sheave->H = H_next;
    if (!sheave->tangents(P, Cp, r)) return false;
    if (change < 1e-15) break;
  }
  return true;
}

/// Lengths (eq. 5) and the 3-D points and direction of a cable from its plane sheave; u is
/// the horizontal unit vector of the plane, A its origin.
template <typename T, GeometryOutputs kOutputs>
void finish_geometry(const Vec3& A, const Vec2T<T>& P, const Vec2T<T>& Cp, double r, const T& u_x, const T& u_y,
                     const PlaneSheave<T>& sheave, bool centre_moves, CableGeometry<T>* g) {
  using std::atan2;
  using std::sqrt;
  const Vec2T<T>& H = sheave.H;
  const Vec2T<T>& e_D = sheave.e_D;
  const Vec2T<T>& e_K = sheave.e_K;
  g->gamma = wrap_angle<T>(e_D, e_K);

  const Vec2T<T> D = H + r * e_D;
  const Vec2T<T> K = H + r * e_K;
  const Vec2T<T> v_DP = P - D;
  g->l_E = sqrt(v_DP.squaredNorm());
  g->l_d = sqrt((K - Cp).squaredNorm());
  g->L_TE = g->l_E + g->l_d + g->gamma * r;

  // Lift (s, z) to 3-D: X = A + s u + z e_z.
  auto lift = [&](const Vec2T<T>& q) { return Vec3T<T>(A.x() + q.x() * u_x, A.y() + q.x() * u_y, A.z() + q.y()); };
  g->H = lift(H);
  g->D = lift(D);
  g->K = lift(K);
  g->u_E = Vec3T<T>(v_DP.x() * u_x, v_DP.x() * u_y, v_DP.y()) / g->l_E;

  if constexpr (kOutputs == GeometryOutputs::kAll) {
    g->alpha = atan2(-u_y, u_x);
    g->beta = centre_moves ? atan2(H.y(), H.x()) : T(0.0);
    g->theta = atan2(e_D.y(), e_D.x());
    g->theta_K = atan2(e_K.y(), e_K.x());
  }
}

}  // namespace detail

/// IGM_E of cable (A, C) at platform position p, for the pulley design `pulley`.
/// `exact_dr` selects the exact universal-joint equilibrium (MODEL.md §3): the lever arm
/// bisects the actual cable directions K->C and D->P instead of the rays A->C and A->P.
/// Joint none (h = r_p = 0) gives the standard model: D = K = A.
/// With GeometryOutputs::kLengths the angles alpha, beta, theta, theta_K are left at 0.
template <typename T, GeometryOutputs kOutputs = GeometryOutputs::kAll>
CableGeometry<T> cable_geometry(const Vec3& A, const Vec3& C, const PulleyDesign& pulley,
                                const Vec3T<T>& p, bool exact_dr = false) {
  using std::sqrt;
  CableGeometry<T> g;
  const double r = effective_radius(pulley);
  const Vec3T<T> p_AP = p - A.cast<T>();
  const T s_P = sqrt(p_AP.x() * p_AP.x() + p_AP.y() * p_AP.y());
  if (!(value_of(s_P) > 1e-12)) {
    g.status = GeometryStatus::kOnSwivelAxis;
    return g;
  }
  const T u_x = p_AP.x() / s_P;
  const T u_y = p_AP.y() / s_P;
  const Vec2T<T> P(s_P, p_AP.z());
  const Vec2T<T> Cp(T(0.0), T(C.z() - A.z()));

  detail::PlaneSheave<T> sheave;
  sheave.H = pulley_centre<T>(pulley, P);
  const bool exact = exact_dr && has_exact_equilibrium(pulley.joint);
  if (!sheave.tangents(P, Cp, r) ||
      (exact && !detail::solve_exact_lever_arm<T>(P, Cp, effective_lever_arm(pulley), r, &sheave))) {
    g.status = GeometryStatus::kInsideSheave;
    return g;
  }
  detail::finish_geometry<T, kOutputs>(A, P, Cp, r, u_x, u_y, sheave, centre_moves_in_plane(pulley.joint), &g);
  return g;
}

/// Whether cable_geometry() can be built at p, without building it (cheap: no tangents).
/// For the exact-DR option the lever arm is a fixed point: the full geometry decides.
inline GeometryStatus geometry_status(const Vec3& A, const Vec3& C, const PulleyDesign& pulley,
                                      const Vec3& p, bool exact_dr = false) {
  if (exact_dr && has_exact_equilibrium(pulley.joint)) {
    return cable_geometry<double, GeometryOutputs::kLengths>(A, C, pulley, p, exact_dr).status;
  }
  const double r = effective_radius(pulley);
  const Vec3 p_AP = p - A;
  const double s_P = std::hypot(p_AP.x(), p_AP.y());
  if (!(s_P > 1e-12)) return GeometryStatus::kOnSwivelAxis;
  const Vec2T<double> P(s_P, p_AP.z());
  const Vec2T<double> H = pulley_centre<double>(pulley, P);
  const Vec2T<double> Cp(0.0, C.z() - A.z());
  if (!((P - H).norm() > r) || !((Cp - H).norm() > r)) return GeometryStatus::kInsideSheave;
  return GeometryStatus::kValid;
}

/// IGM_E of a cable on its mount (MODEL.md §11): on a vertical axis the function above; on
/// another axis the same construction in the pulley's frame, its points and direction turned
/// back into the base frame (angles stay the pulley frame's).
template <typename T, GeometryOutputs kOutputs = GeometryOutputs::kAll>
CableGeometry<T> cable_geometry(const CableMount& mount, const PulleyDesign& pulley, const Vec3T<T>& p,
                                bool exact_dr = false) {
  if (mount.vertical) return cable_geometry<T, kOutputs>(mount.A, mount.C, pulley, p, exact_dr);
  CableGeometry<T> g = cable_geometry<T, kOutputs>(mount.A, mount.local_winch(), pulley, mount.local<T>(p), exact_dr);
  if (!g.valid()) return g;
  g.H = mount.global<T>(g.H);
  g.K = mount.global<T>(g.K);
  g.D = mount.global<T>(g.D);
  g.u_E = mount.to_local.transpose().cast<T>() * g.u_E;
  return g;
}

/// geometry_status on a mount (see cable_geometry above).
inline GeometryStatus geometry_status(const CableMount& mount, const PulleyDesign& pulley, const Vec3& p,
                                      bool exact_dr = false) {
  if (mount.vertical) return geometry_status(mount.A, mount.C, pulley, p, exact_dr);
  return geometry_status(mount.A, mount.local_winch(), pulley, mount.local<double>(p), exact_dr);
}

}  // namespace cdpr::core
