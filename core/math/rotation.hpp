#pragma once
// Orientations of a rigid platform (MODEL.md §9): stored as rotation matrices, converted to
// roll/pitch/yaw only at the edges. R = Rz(yaw) Ry(pitch) Rx(roll), angles about the base
// frame's fixed axes x, then y, then z; rad.

#include <Eigen/Core>
#include <cmath>

#include "core/math/scalar.hpp"

namespace cdpr::core {

/// Rz(yaw) Ry(pitch) Rx(roll) of rpy = (roll, pitch, yaw), rad.
Mat3 rotation_from_rpy(const Vec3& rpy);

/// The (roll, pitch, yaw) of R with pitch in [-pi/2, pi/2] (rad); the inverse of
/// rotation_from_rpy away from |pitch| = pi/2.
Vec3 rpy_from_rotation(const Mat3& R);

/// [v]x, the matrix of v x (.).
template <typename T>
Eigen::Matrix<T, 3, 3> skew(const Vec3T<T>& v) {
  Eigen::Matrix<T, 3, 3> m;
  m << T(0.0), -v.z(), v.y(), v.z(), T(0.0), -v.x(), -v.y(), v.x(), T(0.0);
  return m;
}
inline Mat3 skew(const Vec3& v) { return skew<double>(v); }

/// exp([w]x) for double or Jet (Rodrigues' formula; its series near w = 0, where the Jets'
/// first derivatives are those of [w]x).
template <typename T>
Eigen::Matrix<T, 3, 3> rotation_exp(const Vec3T<T>& w) {
  using std::cos;
  using std::sin;
  using std::sqrt;
  const T theta2 = w.squaredNorm();
  T a, b;  // exp([w]x) = I + a [w]x + b [w]x^2
  if (value_of(theta2) > 1e-16) {
    const T theta = sqrt(theta2);
    a = sin(theta) / theta;
    b = (T(1.0) - cos(theta)) / theta2;
  } else {
    a = T(1.0) - theta2 / T(6.0);
    b = T(0.5) - theta2 / T(24.0);
  }
  const Eigen::Matrix<T, 3, 3> K = skew<T>(w);
  return Eigen::Matrix<T, 3, 3>::Identity() + a * K + b * K * K;
}
/// exp([w]x): the rotation by |w| about w (rad).
inline Mat3 rotation_exp(const Vec3& w) { return rotation_exp<double>(w); }

/// The right Jacobian of exp: exp([w + dw]x) = exp([w]x) exp([Jr(w) dw]x) to first order.
Mat3 right_jacobian(const Vec3& w);

/// log(R): the rotation vector w (|w| in [0, pi], rad) with exp([w]x) = R; accurate near the
/// identity (from the quaternion).
Vec3 rotation_log(const Mat3& R);

/// The angle of R_des^T R, in [0, pi] (rad): the orientation error of MODEL.md §9.
double orientation_error(const Mat3& R_des, const Mat3& R);

/// |pitch| must stay below 90 degrees, where roll and yaw turn about the same axis.
/// @throws std::invalid_argument naming the angle and the limit, or a non-finite angle.
void require_valid_rpy(const Vec3& rpy, const std::string& what);

}  // namespace cdpr::core
