#include "core/cable/cable_law.hpp"

#include <fmt/format.h>

#include <cmath>
#include <limits>
#include <optional>
#include <stdexcept>

namespace cdpr::core {

std::optional<double> turning_strain(double E1, double E2, double E3) {
  if (E3 == 0.0) {
    if (E2 < 0.0) return -E1 / (2.0 * E2);
    return std::nullopt;
  }
  const double discriminant = 4.0 * E2 * E2 - 12.0 * E3 * E1;
  if (discriminant < 0.0) return std::nullopt;  // E3 > 0 here: increasing everywhere
  const double root = std::sqrt(discriminant);
  std::optional<double> smallest;
  for (const double e : {(-2.0 * E2 - root) / (6.0 * E3), (-2.0 * E2 + root) / (6.0 * E3)}) {
    if (e > 0.0 && (!smallest || e < *smallest)) smallest = e;
  }
  return smallest;
}

double CableLaw::tension(double strain) const {
  if (!stiffens() || strain <= 0.0) return axial_ * strain;
  return strain * (axial_ + strain * (e2s_ + e3s_ * strain));
}

double CableLaw::tangent(double strain) const {
  if (!stiffens() || strain <= 0.0) return axial_;
  return axial_ + strain * (2.0 * e2s_ + 3.0 * e3s_ * strain);
}

double CableLaw::strain_of(double t) const {
  if (!stiffens() || t <= 0.0) return t * compliance_;
  // Newton on t(ε) = t from the linear law's strain, kept inside a bracket [lo, hi] of the
  // increasing branch, bisecting where a step leaves it.
  const std::optional<double> turn = turning_strain(axial_, e2s_, e3s_);
  double lo = 0.0, hi = turn.value_or(std::numeric_limits<double>::infinity());
  if (turn && tension(*turn) < t) return std::numeric_limits<double>::quiet_NaN();
  double e = std::min(t * compliance_, 0.5 * (lo + hi));
  for (int iteration = 0; iteration < 100; ++iteration) {
    const double f = tension(e) - t;
    if (f == 0.0) break;
    (f > 0.0 ? hi : lo) = e;
    double next = e - f / tangent(e);
    if (!(next > lo && next < hi)) next = std::isfinite(hi) ? 0.5 * (lo + hi) : 2.0 * e;
    if (std::abs(next - e) <= 4.0 * std::numeric_limits<double>::epsilon() * e) {
      e = next;
      break;
    }
    e = next;
  }
  return e;
}

}  // namespace cdpr::core
