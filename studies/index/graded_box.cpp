#include "studies/index/graded_box.hpp"

#include <cmath>

namespace cdpr::studies {

namespace {

constexpr double kTwoPi = 6.283185307179586476925286766559;

double sin2_map(double u) { return u - std::sin(kTwoPi * u) / kTwoPi; }
double sin2_derivative(double u) { return 1.0 - std::cos(kTwoPi * u); }

// The faces exactly: u = 0 and 1 are the box's own faces, not a rounding off.
double along(double min, double max, double u) {
  if (u <= 0.0) return min;
  if (u >= 1.0) return max;
  return min + (max - min) * sin2_map(u);
}

}  // namespace

core::Vec3 GradedBox::position(const core::Vec3& u) const {
  return {along(box_.min.x(), box_.max.x(), u.x()), along(box_.min.y(), box_.max.y(), u.y()),
          along(box_.min.z(), box_.max.z(), u.z())};
}

double GradedBox::jacobian(const core::Vec3& u) const {
  return (box_.max - box_.min).prod() * sin2_derivative(u.x()) * sin2_derivative(u.y()) * sin2_derivative(u.z());
}

}  // namespace cdpr::studies
