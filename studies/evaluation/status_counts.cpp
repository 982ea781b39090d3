#include "studies/evaluation/status_counts.hpp"

namespace cdpr::studies {

std::size_t StatusCounts::total() const {
  std::size_t n = 0;
  for (std::size_t c : by_status) n += c;
  return n;
}

StatusCounts count_statuses(const std::vector<PointRecord>& records) {
  StatusCounts counts;
  for (const PointRecord& r : records) counts.add(r.status, r.pushing());
  return counts;
}

}  // namespace cdpr::studies
