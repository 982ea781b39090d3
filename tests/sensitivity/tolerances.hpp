// Named tolerances of the sensitivity tests.
#pragma once

namespace cdpr::sensitivity::test {

/// Exact arithmetic up to rounding (parabola vertices of quadratics, linear interpolation).
inline constexpr double kExact = 1e-10;
/// Golden-section tolerance asked for in the tests.
inline constexpr double kSearchTolerance = 1e-9;
/// What a golden-section search with kSearchTolerance must achieve on the argmin.
inline constexpr double kSearch = 1e-7;

}  // namespace cdpr::sensitivity::test
