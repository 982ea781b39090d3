#include "sensitivity/golden_section.hpp"

#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

#include "sensitivity/detail/checks.hpp"
#include "sensitivity/detail/minimisation_key.hpp"

namespace cdpr::sensitivity {
namespace {

// 1 / phi = (sqrt(5) - 1) / 2.
constexpr double kInverseGoldenRatio = 0.61803398874989484820;

// Order on responses with every non-finite value last.

}  // namespace

ScalarMinimum golden_section_minimize(const std::function<double(double)>& f, double lo,
                                      double hi, const GoldenSectionOptions& options) {
  if (!f) throw std::invalid_argument("golden_section_minimize: the function is empty");
  if (!std::isfinite(lo) || !std::isfinite(hi) || !(lo <= hi)) {
    throw std::invalid_argument("golden_section_minimize: lo = " + detail::format(lo) +
                                " must not exceed hi = " + detail::format(hi) +
                                " and both must be finite");
  }
  if (!(options.tolerance > 0.0) || !std::isfinite(options.tolerance)) {
    throw std::invalid_argument("golden_section_minimize: tolerance = " +
                                detail::format(options.tolerance) +
                                " must be positive and finite");
  }
  if (options.max_iterations < 1) {
    throw std::invalid_argument("golden_section_minimize: max_iterations = " +
                                std::to_string(options.max_iterations) + " must be at least 1");
  }

  ScalarMinimum best;
  auto consider = [&best](double t, double v) {
    if (detail::minimisation_key(v) < detail::minimisation_key(best.value)) {
      best.argmin = t;
      best.value = v;
    }
  };
  double a = lo;
  double b = hi;
  double c = b - kInverseGoldenRatio * (b - a);
  double d = a + kInverseGoldenRatio * (b - a);
  double fc = f(c);
  double fd = f(d);
  int iterations = 0;
  while (b - a > options.tolerance && iterations < options.max_iterations) {
    if (detail::minimisation_key(fc) <= detail::minimisation_key(fd)) {
      b = d;
      d = c;
      fd = fc;
      c = b - kInverseGoldenRatio * (b - a);
      fc = f(c);
    } else {
      a = c;
      c = d;
      fc = fd;
      d = a + kInverseGoldenRatio * (b - a);
      fd = f(d);
    }
    ++iterations;
  }
  best.argmin = c;
  best.value = fc;
  consider(d, fd);
  consider(lo, f(lo));
  consider(hi, f(hi));
  best.iterations = iterations;
  best.converged = b - a <= options.tolerance;
  best.at_lower_end = best.argmin - lo <= options.tolerance;
  best.at_upper_end = hi - best.argmin <= options.tolerance;
  return best;
}

}  // namespace cdpr::sensitivity
