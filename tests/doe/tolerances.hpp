// Named tolerances of the doe tests.
#pragma once

namespace cdpr::doe::test {

/// Exact arithmetic up to rounding (effects of synthetic responses, Yates vs least squares).
inline constexpr double kExact = 1e-10;
/// Against references computed to 30 digits (mpmath).
inline constexpr double kReference = 1e-9;
/// Against printed tables with 4 decimals.
inline constexpr double kTable = 5e-5;
/// Against Lenth's (1989) table with 2 decimals.
inline constexpr double kLenthTable = 5e-3;

}  // namespace cdpr::doe::test
