#pragma once

#include <string>
#include <vector>

#include "doe/effects.hpp"

namespace cdpr::doe {

/// One point of a half-normal plot.
struct HalfNormalPoint {
  std::string label;
  double abs_effect = 0.0;  ///< |effect|
  double quantile = 0.0;    ///< half-normal quantile Phi^-1(0.5 + 0.5 (i - 0.5) / m)
};

/// Half-normal plot data: the m effects sorted by |effect| ascending, the i-th
/// (i = 1..m) paired with Phi^-1(0.5 + 0.5 (i - 0.5) / m). Ties keep table order.
/// @throws std::invalid_argument if the table has no effects.
std::vector<HalfNormalPoint> half_normal_plot(const EffectTable& table);

}  // namespace cdpr::doe
