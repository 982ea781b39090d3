#pragma once
// One elastic catenary (Irvine, "Cable Structures", 1981, §2.2), the building block of cable
// sag (docs/sag.md): a cable of unstretched length L0, axial stiffness E S and weight w per
// metre of unstretched cable, hanging in its vertical plane from a start point at (0, 0) to an
// end point at (x_e, z_e), x_e >= 0 horizontal, z up. With s in [0, L0] the unstretched arc
// length from the start, the tension's components are H (horizontal, constant) and
// V(s) = V_e - w (L0 - s) (vertical), and
//   x(s) = H s / (E S) + (H / w) [asinh(V(s) / H) - asinh(V(0) / H)],
//   z(s) = (V(0) s + w s^2 / 2) / (E S) + (T(s) - T(0)) / w,   T = sqrt(H^2 + V^2).
// Both are evaluated in forms without the 1/w cancellation, so w -> 0 is the straight
// elastic cable.

#include <Eigen/Core>
#include <array>
#include <cmath>
#include <vector>

#include "core/math/scalar.hpp"

namespace cdpr::core {

struct CatenaryCable {
  double unstretched_length = 0.0;  ///< L0, m
  double axial_stiffness = 0.0;     ///< E S, N
  double weight_per_length = 0.0;   ///< w = linear mass x g, N per metre of unstretched cable
};

/// The tension's components at the end point: H > 0 horizontal, V_e vertical (N). The cable
/// pulls the end point with (-H, -V_e) and the start point with (H, V_e - w L0).
struct CatenaryForces {
  double horizontal = 0.0;
  double vertical_end = 0.0;
};

enum class CatenaryStatus {
  kConverged,
  kNotConverged,  ///< Newton's method did not reach the tolerance (e.g. H driven to 0)
};

struct CatenarySolution {
  CatenaryStatus status = CatenaryStatus::kNotConverged;
  CatenaryForces forces;
  int iterations = 0;
  double residual = 0.0;  ///< |end point - target|, m
};

namespace detail {

inline double asinh_of(double t) { return std::asinh(t); }
template <int N>
ceres::Jet<double, N> asinh_of(const ceres::Jet<double, N>& t) {
  ceres::Jet<double, N> r;
  r.a = std::asinh(t.a);
  r.v = t.v / std::sqrt(1.0 + t.a * t.a);
  return r;
}

/// (H / w) (asinh(V(s) / H) - asinh(V(0) / H)), the horizontal catenary part: on a short
/// interval (w s < 0.1 H) the integral of 1 / sqrt(1 + t^2) by five-point Gauss-Legendre
/// (exact to ~1e-16 there), so that w -> 0 divides nothing by w.
template <typename T>
T horizontal_catenary_part(const T& H, const T& V0, double w, const T& s) {
  using std::sqrt;
  const T Vs = V0 + w * s;
  if (w * value_of(s) >= 0.1 * value_of(H)) return H / w * (asinh_of(Vs / H) - asinh_of(V0 / H));
  static constexpr std::array<double, 5> nodes = {-0.9061798459386640, -0.5384693101056831, 0.0, 0.5384693101056831,
                                                  0.9061798459386640};
  static constexpr std::array<double, 5> weights = {0.2369268850561891, 0.4786286704993665, 0.5688888888888889,
                                                    0.4786286704993665, 0.2369268850561891};
  const T mid = (Vs + V0) / (2.0 * H), half = (w * s) / (2.0 * H);
  T mean(0.0);
  for (std::size_t k = 0; k < nodes.size(); ++k) {
    const T t = mid + half * nodes[k];
    mean += 0.5 * weights[k] / sqrt(1.0 + t * t);
  }
  return s * mean;
}

}  // namespace detail

/// The point at unstretched arc length s of a catenary of unstretched length L0 (E S, w) under
/// end forces (H, V_e), for double or Jet (the unknowns of a coupled problem), m.
template <typename T>
Vec2T<T> catenary_point_t(const T& L0, double EA, double w, const T& H, const T& Ve, const T& s) {
  using std::sqrt;
  const T V0 = Ve - w * L0;
  const T Vs = V0 + w * s;
  // (T(s) - T(0)) / w = s (V(s) + V(0)) / (T(s) + T(0)): the same without the division by w.
  const T vertical = s * (Vs + V0) / (sqrt(H * H + Vs * Vs) + sqrt(H * H + V0 * V0));
  return {H * s / EA + detail::horizontal_catenary_part<T>(H, V0, w, s), (V0 * s + 0.5 * w * s * s) / EA + vertical};
}

/// The point at unstretched arc length s of the cable under `forces`, m (start at the origin).
Eigen::Vector2d catenary_point(const CatenaryCable& cable, const CatenaryForces& forces, double s);

/// The forces that put the end at (x_e, z_e): Newton's method on (H, V_e) with Jet
/// derivatives, from the inextensible catenary's estimate (Peyrot and Goulois), step halving.
/// Converged when the end is within 1e-12 of the span (m) of the target.
/// @throws std::invalid_argument for L0, E S <= 0, w < 0, x_e < 0 or a non-finite input,
///         naming it.
CatenarySolution solve_catenary(const CatenaryCable& cable, double x_end, double z_end);

/// Points at `count` equal steps of s from 0 to L0 (both ends included), m.
std::vector<Eigen::Vector2d> catenary_curve(const CatenaryCable& cable, const CatenaryForces& forces, int count);

}  // namespace cdpr::core
