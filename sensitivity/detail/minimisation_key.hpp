#pragma once
// The order in which the minimisers compare values: a non-finite value (a failed
// evaluation) is worse than any finite one, never the minimum.

#include <cmath>
#include <limits>

namespace cdpr::sensitivity::detail {

inline double minimisation_key(double v) { return std::isfinite(v) ? v : std::numeric_limits<double>::infinity(); }

}  // namespace cdpr::sensitivity::detail
