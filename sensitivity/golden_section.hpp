#pragma once

#include <functional>

namespace cdpr::sensitivity {

/// Stopping rule of a golden-section search.
struct GoldenSectionOptions {
  double tolerance = 1e-9;   ///< stop when the bracket is at most this wide (units of t)
  int max_iterations = 200;  ///< at most this many bracket reductions
};

/// Result of a one-dimensional minimisation.
struct ScalarMinimum {
  double argmin = 0.0;
  double value = 0.0;         ///< f(argmin); not finite only if f was nowhere finite
  int iterations = 0;         ///< bracket reductions done
  bool converged = false;     ///< the bracket shrank to the tolerance
  bool at_lower_end = false;  ///< argmin is within the tolerance of lo
  bool at_upper_end = false;  ///< argmin is within the tolerance of hi
};

/// Minimum of f on [lo, hi] by golden-section search, exact for a unimodal f (otherwise a
/// local minimum). The ends are evaluated too and returned when strictly better than the
/// final bracket, so a monotone f gives its end. Non-finite values of f count as +inf.
/// @throws std::invalid_argument if f is empty, lo or hi is not finite, lo > hi, the
///         tolerance is not positive and finite, or max_iterations < 1.
ScalarMinimum golden_section_minimize(const std::function<double(double)>& f, double lo,
                                      double hi, const GoldenSectionOptions& options = {});

}  // namespace cdpr::sensitivity
