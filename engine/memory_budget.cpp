#include "engine/memory_budget.hpp"

#include <fmt/format.h>

#include <cmath>
#include <stdexcept>

namespace cdpr::engine {

void require_memory(const std::string& what, double items, double bytes_per_item, double budget) {
  const double bytes = items * bytes_per_item;
  if (!std::isfinite(bytes) || bytes > budget) {
    constexpr double kGiB = 1024.0 * 1024 * 1024;
    throw std::invalid_argument(fmt::format(
        "{} has {:.4g} points, {:.3g} GiB in memory: more than the budget of {:.3g} GiB "
        "(--max-memory)",
        what, items, bytes / kGiB, budget / kGiB));
  }
}

}  // namespace cdpr::engine
