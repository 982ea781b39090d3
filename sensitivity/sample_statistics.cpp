#include "sensitivity/sample_statistics.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace cdpr::sensitivity {

namespace {

// Linear interpolation between order statistics (type 7, as R and NumPy by default).
double quantile(const std::vector<double>& sorted, double p) {
  const double h = p * static_cast<double>(sorted.size() - 1);
  const auto lo = static_cast<std::size_t>(std::floor(h));
  const std::size_t hi = std::min(lo + 1, sorted.size() - 1);
  return sorted[lo] + (h - static_cast<double>(lo)) * (sorted[hi] - sorted[lo]);
}

}  // namespace

SampleStatistics sample_statistics(std::vector<double> values, std::size_t bins) {
  if (values.size() < 2) throw std::invalid_argument("sample_statistics: at least 2 values");
  if (bins < 1) throw std::invalid_argument("sample_statistics: at least 1 bin");
  for (double v : values) {
    if (!std::isfinite(v)) throw std::invalid_argument("sample_statistics: a value is not finite");
  }
  std::sort(values.begin(), values.end());
  SampleStatistics s;
  s.n = values.size();
  double sum = 0.0;
  for (double v : values) sum += v;
  s.mean = sum / static_cast<double>(s.n);
  double ss = 0.0;
  for (double v : values) ss += (v - s.mean) * (v - s.mean);
  s.sd = std::sqrt(ss / static_cast<double>(s.n - 1));
  s.min = values.front();
  s.max = values.back();
  s.p05 = quantile(values, 0.05);
  s.median = quantile(values, 0.5);
  s.p95 = quantile(values, 0.95);
  s.counts.assign(bins, 0);
  s.bin_width = (s.max - s.min) / static_cast<double>(bins);
  for (double v : values) {
    const std::size_t k = s.bin_width > 0.0 ? static_cast<std::size_t>((v - s.min) / s.bin_width) : 0;
    ++s.counts[std::min(k, bins - 1)];
  }
  return s;
}

}  // namespace cdpr::sensitivity
