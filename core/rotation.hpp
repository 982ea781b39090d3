#pragma once
// Orientations of a rigid platform (MODEL.md §9): stored as rotation matrices, converted to
// roll/pitch/yaw only at the edges. R = Rz(yaw) Ry(pitch) Rx(roll), angles about the base
// frame's fixed axes x, then y, then z; rad.

#include <Eigen/Core>

#include "core/robot.hpp"

namespace cdpr::core {

using Mat3 = Eigen::Matrix3d;

/// Rz(yaw) Ry(pitch) Rx(roll) of rpy = (roll, pitch, yaw), rad.
Mat3 rotation_from_rpy(const Vec3& rpy);

/// The (roll, pitch, yaw) of R with pitch in [-pi/2, pi/2] (rad); the inverse of
/// rotation_from_rpy away from |pitch| = pi/2.
Vec3 rpy_from_rotation(const Mat3& R);

/// exp([w]x): the rotation by |w| about w (rad).
Mat3 rotation_exp(const Vec3& w);

/// [v]x, the matrix of v x (.).
Mat3 skew(const Vec3& v);

/// The angle of R_des^T R, in [0, pi] (rad): the orientation error of MODEL.md §9.
double orientation_error(const Mat3& R_des, const Mat3& R);

/// |pitch| must stay below 90 degrees, where roll and yaw turn about the same axis.
/// @throws std::invalid_argument naming the angle and the limit, or a non-finite angle.
void require_valid_rpy(const Vec3& rpy, const std::string& what);

}  // namespace cdpr::core
