#pragma once
// Statics of the point-mass platform held by three cables (MODEL.md §4, eqs. 11-12).

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <cmath>

#include "core/math/scalar.hpp"

namespace cdpr::core {

/// Smallest |det[u_1 u_2 u_3]| for which the three cable directions span space.
constexpr double kMinWrenchDeterminant = 1e-12;

template <typename T>
T determinant_3(const Vec3T<T>& a, const Vec3T<T>& b, const Vec3T<T>& c) {
  return a.dot(b.cross(c));
}

/// Tensions t of three cables with unit directions u_i (from the pulley towards P) that
/// balance the external force: sum_i t_i u_i = w_ext, by Cramer's rule (exact for Jets).
/// Returns false when the directions are (nearly) coplanar.
template <typename T>
bool solve_tensions(const Vec3T<T>& u1, const Vec3T<T>& u2, const Vec3T<T>& u3,
                    const Vec3T<T>& w_ext, Vec3T<T>* tensions) {
  const T det = determinant_3<T>(u1, u2, u3);
  using std::abs;
  if (!(std::abs(value_of(det)) > kMinWrenchDeterminant)) return false;
  (*tensions)[0] = determinant_3<T>(w_ext, u2, u3) / det;
  (*tensions)[1] = determinant_3<T>(u1, w_ext, u3) / det;
  (*tensions)[2] = determinant_3<T>(u1, u2, w_ext) / det;
  return true;
}

}  // namespace cdpr::core
