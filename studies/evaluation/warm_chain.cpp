#include "studies/evaluation/warm_chain.hpp"

#include <algorithm>
#include <utility>

namespace cdpr::studies {

void WarmChain::prepare(const std::vector<core::Vec3>& points, std::size_t i, core::Command* command) {
  if (!enabled_ || (i - begin_) % engine::kWarmTile == 0) solved_ = 0;
  if (solved_ > 0 && (points[i] - points[i - 1]).norm() > neighbour_) solved_ = 0;
  command->warm = solved_ > 0 ? &before_ : nullptr;
  command->warm_second = solved_ > 1 ? &second_ : nullptr;  // the model extrapolates only along even steps
}

void WarmChain::solved() {
  std::swap(second_, before_);
  std::swap(before_, current_);
  solved_ = std::min(solved_ + 1, 2);
}

}  // namespace cdpr::studies
