#include "studies/experiment/global_index.hpp"

#include <fmt/format.h>

#include <cmath>
#include <limits>

namespace cdpr::studies {

core::GridSpec index_grid(const core::AxisBox& box, std::size_t points) {
  if (points < kMinIndexPoints) {
    throw std::invalid_argument(fmt::format("--points = {} must be at least {} (2 per axis)", points, kMinIndexPoints));
  }
  const int n = static_cast<int>(std::ceil(std::cbrt(static_cast<double>(points)) - 1e-9));
  core::GridSpec grid;
  grid.origin = box.min;
  grid.n = {n, n, n};
  grid.spacing = (box.max - box.min) / (n - 1);
  return grid;
}

std::string box_key(const core::AxisBox& box, std::size_t points) {
  return fmt::format("box {:.17g} {:.17g} {:.17g} {:.17g} {:.17g} {:.17g} points {}", box.min.x(), box.min.y(),
                     box.min.z(), box.max.x(), box.max.y(), box.max.z(), points);
}

GlobalIndex global_index(const StudyContext& ctx, const std::vector<core::Vec3>& points,
                         const std::string& name, const std::string& points_key) {
  return ctx.stage<GlobalIndex>(name, "global index " + points_key, [&] {
    const std::vector<PointRecord> records = ctx.evaluate(name, points);
    GlobalIndex g;
    double sum = 0.0;
    for (std::size_t i = 0; i < records.size(); ++i) {
      if (records[i].feasible()) {
        sum += records[i].error;
        ++g.feasible;
      } else {
        g.infeasible.push_back(i);
      }
    }
    g.index = g.feasible ? sum / static_cast<double>(g.feasible) : std::numeric_limits<double>::quiet_NaN();
    g.counts = count_statuses(records);
    return g;
  });
}

}  // namespace cdpr::studies
