#include "core/math/trilateration.hpp"

#include <Eigen/Geometry>
#include <cmath>

namespace cdpr::core {

std::optional<Vec3> lower_sphere_intersection(const std::array<Vec3, 3>& centres,
                                              const Vec3& radii) {
  const Vec3 v12 = centres[1] - centres[0];
  const Vec3 v13 = centres[2] - centres[0];
  const double d = v12.norm();
  if (!(d > 0.0)) return std::nullopt;
  const Vec3 ex = v12 / d;
  const double i = ex.dot(v13);
  const Vec3 ey_raw = v13 - i * ex;
  const double j = ey_raw.norm();
  if (!(j > 1e-12 * d)) return std::nullopt;
  const Vec3 ey = ey_raw / j;
  Vec3 ez = ex.cross(ey);
  const double r1 = radii[0], r2 = radii[1], r3 = radii[2];
  const double x = (r1 * r1 - r2 * r2 + d * d) / (2.0 * d);
  const double y = (r1 * r1 - r3 * r3 + i * i + j * j) / (2.0 * j) - i * x / j;
  const double z_squared = r1 * r1 - x * x - y * y;
  if (!(z_squared >= 0.0)) return std::nullopt;
  const double z = std::sqrt(z_squared);
  if (ez.z() > 0.0) ez = -ez;  // point ez downwards: the lower solution is + z ez
  return Vec3(centres[0] + x * ex + y * ey + z * ez);
}

}  // namespace cdpr::core
