#pragma once

#include <cstddef>
#include <vector>

namespace cdpr::sensitivity {

/// Least-squares line through the origin y = slope x (e.g. the locus h = slope r_p).
struct OriginLineFit {
  double slope = 0.0;
  double rms_residual = 0.0;  ///< sqrt(sum r_k^2 / n), r_k = y_k - slope x_k
  double max_residual = 0.0;  ///< max |r_k|
  std::size_t count = 0;      ///< points fitted
};

/// Ordinary least-squares line y = intercept + slope x, for comparison with the line
/// through the origin.
struct LineFit {
  double intercept = 0.0;
  double slope = 0.0;
  double rms_residual = 0.0;  ///< sqrt(sum r_k^2 / n), r_k = y_k - intercept - slope x_k
  double max_residual = 0.0;  ///< max |r_k|
  std::size_t count = 0;      ///< points fitted
};

/// slope = sum x y / sum x^2.
/// @throws std::invalid_argument if the sizes differ, there are no points, a value is not
///         finite, or every x is 0.
OriginLineFit fit_line_through_origin(const std::vector<double>& x, const std::vector<double>& y);

/// slope = sum (x - mean x)(y - mean y) / sum (x - mean x)^2, intercept = mean y - slope mean x.
/// @throws std::invalid_argument if the sizes differ, there are fewer than 2 points, a
///         value is not finite, or every x is the same.
LineFit fit_line(const std::vector<double>& x, const std::vector<double>& y);

}  // namespace cdpr::sensitivity
