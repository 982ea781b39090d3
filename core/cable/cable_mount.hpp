#pragma once
// Where a cable is mounted on the frame (MODEL.md §11): its pulley's swivel point A, the
// winch's exit point C on the swivel axis behind it, and the axis a. The geometry of §3 is
// written for a vertical axis; a pulley on another axis is computed in its own frame, the
// rotation Q that takes a onto +z, and the results turned back. A vertical axis (the paper's,
// every preset's) takes no rotation at all, so its numbers are the paper's to the bit.

#include "core/math/scalar.hpp"

namespace cdpr::core {

struct CableMount {
  Vec3 A = Vec3::Zero();     ///< swivel point, m
  Vec3 C = Vec3::Zero();     ///< winch exit point, m: A - l a
  Vec3 axis = Vec3::UnitZ();  ///< unit swivel axis a
  bool vertical = true;      ///< a is exactly +z: no rotation
  Mat3 to_local = Mat3::Identity();  ///< Q: rows e1, e2, a, right-handed (Q a = e_z)

  /// The mount of a pulley at A with winch C on the unit axis a (not checked here: Robot's
  /// validate refuses a zero or non-unit axis and a winch off it).
  static CableMount on_axis(const Vec3& A, const Vec3& C, const Vec3& axis) {
    CableMount m;
    m.A = A;
    m.C = C;
    m.axis = axis;
    m.vertical = axis.x() == 0.0 && axis.y() == 0.0 && axis.z() == 1.0;
    if (m.vertical) return m;
    // e1 perpendicular to a, from the base axis least aligned with it; e2 = a x e1.
    const Vec3 seed = std::abs(axis.x()) < 0.9 ? Vec3::UnitX() : Vec3::UnitY();
    const Vec3 e1 = (seed - seed.dot(axis) * axis).normalized();
    const Vec3 e2 = axis.cross(e1);
    m.to_local.row(0) = e1.transpose();
    m.to_local.row(1) = e2.transpose();
    m.to_local.row(2) = axis.transpose();
    return m;
  }

  /// A point of the base frame in the pulley's frame (about A), for double or Jet.
  template <typename T>
  Vec3T<T> local(const Vec3T<T>& x) const {
    return A.cast<T>() + to_local.cast<T>() * (x - A.cast<T>());
  }
  /// A point of the pulley's frame back in the base frame.
  template <typename T>
  Vec3T<T> global(const Vec3T<T>& x) const {
    return A.cast<T>() + to_local.transpose().cast<T>() * (x - A.cast<T>());
  }
  /// The winch in the pulley's frame: on the vertical below A.
  Vec3 local_winch() const { return A - Vec3(0.0, 0.0, (A - C).dot(axis)); }
  /// Height of x above A along the axis, m.
  template <typename T>
  T height(const Vec3T<T>& x) const {
    return vertical ? T(x.z() - A.z()) : T((x - A.cast<T>()).dot(axis.cast<T>()));
  }
};

}  // namespace cdpr::core
