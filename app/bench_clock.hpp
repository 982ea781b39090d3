#pragma once
// The benchmarks' clock: a round of work repeated until enough time has passed, timed as a
// whole (never a timed test: `cdpr bench` prints the ratios measured in one run).

#include <chrono>
#include <cstddef>

namespace cdpr::app {

/// Nanoseconds per item: `round()` does every item once and returns how many it did; it is
/// repeated until at least `min_seconds` have passed.
template <typename Round>
double ns_per_item(double min_seconds, Round round) {
  using Clock = std::chrono::steady_clock;
  long long items = 0;
  const auto start = Clock::now();
  double elapsed = 0.0;
  do {
    items += static_cast<long long>(round());
    elapsed = std::chrono::duration<double>(Clock::now() - start).count();
  } while (elapsed < min_seconds);
  return elapsed * 1e9 / static_cast<double>(items);
}

}  // namespace cdpr::app
