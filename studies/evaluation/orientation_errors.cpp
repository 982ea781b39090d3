#include "studies/evaluation/orientation_errors.hpp"

#include <algorithm>

namespace cdpr::studies {

std::optional<OrientationErrors> orientation_errors(const std::vector<PointRecord>& records, std::size_t begin,
                                                    std::size_t end) {
  if (end == 0) end = records.size();
  OrientationErrors out;
  std::size_t feasible = 0;
  for (std::size_t i = begin; i < end; ++i) {
    const PointRecord& r = records[i];
    if (!r.rigid() || !r.feasible()) continue;
    out.min = feasible == 0 ? r.orientation_error : std::min(out.min, r.orientation_error);
    out.max = feasible == 0 ? r.orientation_error : std::max(out.max, r.orientation_error);
    out.mean += r.orientation_error;
    ++feasible;
  }
  if (feasible == 0) return std::nullopt;
  out.mean /= static_cast<double>(feasible);
  return out;
}

}  // namespace cdpr::studies
