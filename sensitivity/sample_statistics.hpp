#pragma once
// What a sample of a response says on its own: its moments, quantiles and histogram.

#include <cstddef>
#include <vector>

namespace cdpr::sensitivity {

struct SampleStatistics {
  std::size_t n = 0;
  double mean = 0.0, sd = 0.0;  ///< sd with n - 1
  double min = 0.0, p05 = 0.0, median = 0.0, p95 = 0.0, max = 0.0;
  /// Equal-width bins from min to max: counts[k] over [min + k w, min + (k + 1) w).
  std::vector<std::size_t> counts;
  double bin_width = 0.0;
};

/// @throws std::invalid_argument for fewer than 2 values, a non-finite one, or bins < 1.
SampleStatistics sample_statistics(std::vector<double> values, std::size_t bins = 20);

}  // namespace cdpr::sensitivity
