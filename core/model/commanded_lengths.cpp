#include "core/model/commanded_lengths.hpp"

#include <cmath>
#include <stdexcept>

#include <fmt/format.h>

namespace cdpr::core {

void require_commanded_lengths(const CommandedLengths& commanded, int cables) {
  if (static_cast<int>(commanded.lengths.size()) != cables) {
    throw std::invalid_argument(fmt::format("{} commanded lengths for a robot of {} cables", commanded.lengths.size(), cables));
  }
  for (std::size_t i = 0; i < commanded.lengths.size(); ++i) {
    const double L = commanded.lengths[i];
    if (!(std::isfinite(L) && L > 0.0)) {
      throw std::invalid_argument(fmt::format("commanded length of cable {}: {} m, it must be finite and > 0", i + 1, L));
    }
  }
  if (!commanded.start_offset.allFinite()) throw std::invalid_argument("the start offset of the solve is not finite");
}

}  // namespace cdpr::core
