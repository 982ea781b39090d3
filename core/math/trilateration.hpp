#pragma once
// Intersection of three spheres (paper eq. 9), the geometric step of the paper's scheme.

#include <array>
#include <optional>

#include "core/math/scalar.hpp"

namespace cdpr::core {

/// The lower of the two intersection points of three spheres (the "low" solution of eq. 9:
/// cables only pull, so the platform hangs below the pulleys), or nothing when the spheres
/// do not meet or the centres are collinear.
std::optional<Vec3> lower_sphere_intersection(const std::array<Vec3, 3>& centres,
                                              const Vec3& radii);

}  // namespace cdpr::core
