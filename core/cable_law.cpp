#include "core/cable_law.hpp"

#include <fmt/format.h>

#include <cmath>
#include <limits>
#include <optional>
#include <stdexcept>

#include "core/robot.hpp"

namespace cdpr::core {

namespace {

// The smallest strain > 0 where E1 + 2 E2 ε + 3 E3 ε² = 0, if any: where the law stops increasing.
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

}  // namespace

CableLaw CableLaw::of(const Robot& robot, int i, bool elastic) {
  CableLaw law;
  if (!elastic) return law;
  const double S = robot.cable.area();
  law.axial_ = robot.axial_stiffness(i);
  law.compliance_ = 1.0 / law.axial_;
  law.e2s_ = robot.cable.law_e2 * S;
  law.e3s_ = robot.cable.law_e3 * S;
  return law;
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

void validate_cable_law(const Robot& robot) {
  const double E2 = robot.cable.law_e2, E3 = robot.cable.law_e3;
  if (!std::isfinite(E2) || !std::isfinite(E3)) {
    throw std::invalid_argument(fmt::format("cable.law_e2 = {} Pa and cable.law_e3 = {} Pa must be finite", E2, E3));
  }
  for (int i = 0; i < robot.cable_count(); ++i) {
    const double E1 = robot.young_modulus(i);
    const std::optional<double> turn = turning_strain(E1, E2, E3);
    if (!turn) continue;
    const double t = CableLaw::of(robot, i).tension(*turn);
    if (t > robot.cable.max_tension) continue;
    throw std::invalid_argument(fmt::format(
        "cable {}: the law t = S (E1 e + E2 e^2 + E3 e^3) with E1 = {:g} Pa, E2 = {:g} Pa, E3 = {:g} Pa stops "
        "increasing at strain e = {:.6g} (t = {:.6g} N), below T_a = {:g} N: it must increase up to T_a (MODEL.md §10)",
        i + 1, E1, E2, E3, *turn, t, robot.cable.max_tension));
  }
}

std::string describe_cable_law(const Robot& robot) {
  if (!robot.cable.polynomial_law()) return "linear";
  return fmt::format("polynomial E2 = {:g} Pa, E3 = {:g} Pa", robot.cable.law_e2, robot.cable.law_e3);
}

}  // namespace cdpr::core
