#include "sensitivity/uncertainty_band.hpp"

#include <algorithm>
#include <cmath>
#include <iterator>
#include <limits>
#include <stdexcept>

#include "sensitivity/detail/checks.hpp"

namespace cdpr::sensitivity {
namespace {

constexpr double kNoBand = std::numeric_limits<double>::quiet_NaN();

// Response at p, a sweep value or interpolated linearly; NaN if a response used is not finite.
double response_at(const std::vector<double>& parameters, const Eigen::VectorXd& responses,
                   double p, bool& interpolated) {
  const auto upper = std::lower_bound(parameters.begin(), parameters.end(), p);
  const auto k = static_cast<std::size_t>(std::distance(parameters.begin(), upper));
  auto finite_or_nan = [](double v) { return std::isfinite(v) ? v : kNoBand; };
  interpolated = parameters[k] != p;
  if (!interpolated) return finite_or_nan(responses(static_cast<Eigen::Index>(k)));
  const double p0 = parameters[k - 1];
  const double p1 = parameters[k];
  const double r0 = finite_or_nan(responses(static_cast<Eigen::Index>(k - 1)));
  const double r1 = finite_or_nan(responses(static_cast<Eigen::Index>(k)));
  const double w = (p - p0) / (p1 - p0);
  return (1.0 - w) * r0 + w * r1;
}

}  // namespace

UncertaintyBand uncertainty_band(const std::vector<double>& parameters,
                                 const Eigen::VectorXd& responses, double nominal_parameter) {
  detail::check_strictly_increasing("uncertainty_band: parameter", parameters);
  detail::check_same_size("uncertainty_band", "parameters", parameters.size(), "responses",
                          static_cast<std::size_t>(responses.size()));
  if (!(nominal_parameter >= parameters.front() && nominal_parameter <= parameters.back())) {
    throw std::invalid_argument("uncertainty_band: nominal parameter " +
                                detail::format(nominal_parameter) +
                                " lies outside the sweep range [" +
                                detail::format(parameters.front()) + ", " +
                                detail::format(parameters.back()) + "]");
  }
  UncertaintyBand band;
  band.nominal = response_at(parameters, responses, nominal_parameter, band.nominal_interpolated);
  band.min = kNoBand;
  band.max = kNoBand;
  band.argmin = kNoBand;
  band.argmax = kNoBand;
  for (std::size_t k = 0; k < parameters.size(); ++k) {
    const double r = responses(static_cast<Eigen::Index>(k));
    if (!std::isfinite(r)) {
      ++band.excluded;
      continue;
    }
    if (band.count == 0 || r < band.min) {
      band.min = r;
      band.argmin = parameters[k];
    }
    if (band.count == 0 || r > band.max) {
      band.max = r;
      band.argmax = parameters[k];
    }
    ++band.count;
  }
  band.has_exclusions = band.excluded > 0;
  band.minus = band.nominal - band.min;
  band.plus = band.max - band.nominal;
  band.relative_width = (band.max - band.min) / band.nominal;
  return band;
}

UncertaintyBand uncertainty_band(const Sweep1D& sweep, double nominal_parameter) {
  return uncertainty_band(sweep.x, sweep.values, nominal_parameter);
}

}  // namespace cdpr::sensitivity
