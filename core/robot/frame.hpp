#pragma once
// The frame of a robot: the top-view convex hull of its pulleys between the floor (the lowest
// winch, or the robot's floor) and the ceiling (the lowest pulley, or the robot's ceiling). Built once and shared, so that checking a pose allocates nothing.

#include "core/math/convex_hull.hpp"
#include "core/robot/robot.hpp"

namespace cdpr::core {

class Frame {
 public:
  explicit Frame(const Robot& robot);

  /// True when p is finite and inside (boundary included, within 1e-9 m).
  bool contains(const Vec3& p) const;
  /// Where the solvers accept a platform at rest: inside the frame (MODEL.md §11: above a
  /// pulley is allowed, the tangent constructions and the statics decide; through the floor
  /// or outside the top view it is inaccessible).
  bool holds_platform(const Vec3& p) const { return contains(p); }
  /// @throws std::invalid_argument naming the coordinate and the limit when p is not inside.
  void require(const Vec3& p) const;
  /// Volume of the envelope, m^3.
  double volume() const { return top_.area() * (ceiling_ - floor_); }
  double floor() const { return floor_; }
  double ceiling() const { return ceiling_; }
  /// Corners of the bounding box: the top view's extent, from the floor to the ceiling.
  const Vec3& box_min() const { return box_min_; }
  const Vec3& box_max() const { return box_max_; }
  /// Mean of the pulleys' positions: the centre of the preset robots' top view.
  const Vec3& centre() const { return centre_; }

 private:
  std::string robot_name_;
  ConvexPolygon top_;
  double floor_ = 0.0, ceiling_ = 0.0;
  Vec3 box_min_, box_max_, centre_;
};

}  // namespace cdpr::core
