#include "doe/half_normal.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "doe/distributions.hpp"

namespace cdpr::doe {

std::vector<HalfNormalPoint> half_normal_plot(const EffectTable& table) {
  if (table.effects.empty()) {
    throw std::invalid_argument("half-normal plot needs at least one effect, got 0");
  }
  std::vector<HalfNormalPoint> points;
  for (const EffectEstimate& e : table.effects) {
    points.push_back({e.label, std::fabs(e.value), 0.0});
  }
  std::stable_sort(points.begin(), points.end(),
                   [](const HalfNormalPoint& a, const HalfNormalPoint& b) {
                     return a.abs_effect < b.abs_effect;
                   });
  const double m = static_cast<double>(points.size());
  for (std::size_t i = 0; i < points.size(); ++i) {
    points[i].quantile = normal_quantile(0.5 + 0.5 * (static_cast<double>(i) + 0.5) / m);
  }
  return points;
}

}  // namespace cdpr::doe
