#include "core/math/rotation.hpp"

#include <fmt/format.h>

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace cdpr::core {

Mat3 rotation_from_rpy(const Vec3& rpy) {
  return (Eigen::AngleAxisd(rpy.z(), Vec3::UnitZ()) * Eigen::AngleAxisd(rpy.y(), Vec3::UnitY()) *
          Eigen::AngleAxisd(rpy.x(), Vec3::UnitX()))
      .toRotationMatrix();
}

Vec3 rpy_from_rotation(const Mat3& R) {
  const double pitch = std::asin(std::clamp(-R(2, 0), -1.0, 1.0));
  return Vec3(std::atan2(R(2, 1), R(2, 2)), pitch, std::atan2(R(1, 0), R(0, 0)));
}

Mat3 right_jacobian(const Vec3& w) {
  const double theta2 = w.squaredNorm();
  const Mat3 K = skew(w);
  if (theta2 < 1e-16) return Mat3::Identity() - 0.5 * K + K * K / 6.0;
  const double theta = std::sqrt(theta2);
  return Mat3::Identity() - (1.0 - std::cos(theta)) / theta2 * K + (theta - std::sin(theta)) / (theta2 * theta) * K * K;
}

Vec3 rotation_log(const Mat3& R) {
  Eigen::Quaterniond q(R);
  if (q.w() < 0.0) q.coeffs() = -q.coeffs();  // the same rotation, the angle in [0, pi]
  const double s = q.vec().norm();
  const double angle = 2.0 * std::atan2(s, q.w());
  // angle / s -> 2 as s -> 0 (sin(angle / 2) = s).
  return s > 1e-12 ? Vec3(angle / s * q.vec()) : Vec3(2.0 * q.vec());
}

double orientation_error(const Mat3& R_des, const Mat3& R) {
  // The angle from the quaternion, accurate near 0 where acos((trace - 1) / 2) is not.
  const Eigen::Quaterniond q(R_des.transpose() * R);
  return 2.0 * std::atan2(q.vec().norm(), std::abs(q.w()));
}

void require_valid_rpy(const Vec3& rpy, const std::string& what) {
  if (!rpy.allFinite()) {
    throw std::invalid_argument(fmt::format("{} = ({}, {}, {}) rad must be finite", what, rpy.x(), rpy.y(), rpy.z()));
  }
  if (!(std::abs(rpy.y()) < M_PI / 2)) {
    throw std::invalid_argument(fmt::format("{}: pitch = {} deg must be strictly between -90 and 90 deg", what,
                                            rpy.y() * 180.0 / M_PI));
  }
}

}  // namespace cdpr::core
