#pragma once
// Values the tests share.

#include <limits>

namespace cdpr::test {

inline constexpr double kNan = std::numeric_limits<double>::quiet_NaN();

}  // namespace cdpr::test
