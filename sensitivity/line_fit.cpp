#include "sensitivity/line_fit.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include "sensitivity/detail/checks.hpp"

namespace cdpr::sensitivity {
namespace {

void check_points(const std::string& function, const std::vector<double>& x,
                  const std::vector<double>& y, std::size_t min_count) {
  detail::check_same_size(function, "x", x.size(), "y", y.size());
  if (x.size() < min_count) {
    throw std::invalid_argument(function + ": " + std::to_string(x.size()) +
                                " point(s) given; at least " + std::to_string(min_count) +
                                " required");
  }
  for (std::size_t k = 0; k < x.size(); ++k) {
    if (!std::isfinite(x[k]) || !std::isfinite(y[k])) {
      throw std::invalid_argument(function + ": point " + std::to_string(k) + " (" +
                                  detail::format(x[k]) + ", " + detail::format(y[k]) +
                                  ") must be finite");
    }
  }
}

struct Residuals {
  double rms = 0.0;
  double max = 0.0;
};

Residuals residuals(const std::vector<double>& x, const std::vector<double>& y,
                    double intercept, double slope) {
  Residuals r;
  double sum_squares = 0.0;
  for (std::size_t k = 0; k < x.size(); ++k) {
    const double e = y[k] - (intercept + slope * x[k]);
    sum_squares += e * e;
    r.max = std::max(r.max, std::fabs(e));
  }
  r.rms = std::sqrt(sum_squares / static_cast<double>(x.size()));
  return r;
}

}  // namespace

OriginLineFit fit_line_through_origin(const std::vector<double>& x, const std::vector<double>& y) {
  check_points("fit_line_through_origin", x, y, 1);
  double sxx = 0.0;
  double sxy = 0.0;
  for (std::size_t k = 0; k < x.size(); ++k) {
    sxx += x[k] * x[k];
    sxy += x[k] * y[k];
  }
  if (!(sxx > 0.0)) {
    throw std::invalid_argument(
        "fit_line_through_origin: every x is 0; the slope is undetermined");
  }
  OriginLineFit fit;
  fit.slope = sxy / sxx;
  const Residuals r = residuals(x, y, 0.0, fit.slope);
  fit.rms_residual = r.rms;
  fit.max_residual = r.max;
  fit.count = x.size();
  return fit;
}

LineFit fit_line(const std::vector<double>& x, const std::vector<double>& y) {
  check_points("fit_line", x, y, 2);
  const auto n = static_cast<double>(x.size());
  double mean_x = 0.0;
  double mean_y = 0.0;
  for (std::size_t k = 0; k < x.size(); ++k) {
    mean_x += x[k];
    mean_y += y[k];
  }
  mean_x /= n;
  mean_y /= n;
  double sxx = 0.0;
  double sxy = 0.0;
  for (std::size_t k = 0; k < x.size(); ++k) {
    sxx += (x[k] - mean_x) * (x[k] - mean_x);
    sxy += (x[k] - mean_x) * (y[k] - mean_y);
  }
  if (!(sxx > 0.0)) {
    throw std::invalid_argument("fit_line: every x equals " + detail::format(x.front()) +
                                "; the slope is undetermined");
  }
  LineFit fit;
  fit.slope = sxy / sxx;
  fit.intercept = mean_y - fit.slope * mean_x;
  const Residuals r = residuals(x, y, fit.intercept, fit.slope);
  fit.rms_residual = r.rms;
  fit.max_residual = r.max;
  fit.count = x.size();
  return fit;
}

}  // namespace cdpr::sensitivity
