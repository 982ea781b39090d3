// The grid rule: the paper's N-point mean, and how far it is from the integral mean.
#include <fmt/format.h>

#include <cmath>
#include <limits>

#include "studies/index/global_index.hpp"

namespace cdpr::studies {

core::GridSpec index_grid(const core::AxisBox& box, std::size_t points) {
  validate(IndexSettings{IndexRule::kGrid, points});
  const int n = static_cast<int>(std::ceil(std::cbrt(static_cast<double>(points)) - 1e-9));
  core::GridSpec grid;
  grid.origin = box.min;
  grid.n = {n, n, n};
  grid.spacing = (box.max - box.min) / (n - 1);
  return grid;
}

namespace {

// Trapezoid weight of node i of n on one axis: the end nodes stand for half a spacing.
double trapezoid_weight(int i, int n) { return i == 0 || i == n - 1 ? 0.5 : 1.0; }

}  // namespace

GlobalIndex grid_index(const StudyContext& ctx, const core::AxisBox& box, std::size_t points,
                       const std::string& name) {
  const core::GridSpec grid = index_grid(box, points);
  const std::vector<PointRecord> records = ctx.evaluate(name, grid.nodes());
  GlobalIndex g;
  g.rule = IndexRule::kGrid;
  double sum = 0.0, weighted_sum = 0.0, weights = 0.0, orientation_sum = 0.0, weighted_orientation_sum = 0.0;
  bool rigid = false;
  for (int k = 0; k < grid.n[2]; ++k) {
    for (int j = 0; j < grid.n[1]; ++j) {
      for (int i = 0; i < grid.n[0]; ++i) {
        const std::size_t node = grid.index(i, j, k);
        const PointRecord& r = records[node];
        if (r.status != PointStatus::kOutsideFrame) ++g.solves;
        g.set_solves += static_cast<std::size_t>(r.candidates);
        if (!r.feasible()) {
          g.infeasible.push_back(node);
          continue;
        }
        const double w = trapezoid_weight(i, grid.n[0]) * trapezoid_weight(j, grid.n[1]) * trapezoid_weight(k, grid.n[2]);
        sum += r.error;
        orientation_sum += r.orientation_error;
        rigid = rigid || r.rigid();
        weighted_sum += w * r.error;
        weighted_orientation_sum += w * r.orientation_error;
        weights += w;
        ++g.feasible;
      }
    }
  }
  constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
  g.index = g.feasible ? sum / static_cast<double>(g.feasible) : kNaN;
  if (rigid) {
    g.orientation_index = orientation_sum / static_cast<double>(g.feasible);
    g.orientation_index_error = std::abs(g.orientation_index - weighted_orientation_sum / weights);
  }
  g.error = g.feasible ? std::abs(g.index - weighted_sum / weights) : kNaN;
  g.feasible_fraction = static_cast<double>(g.feasible) / static_cast<double>(records.size());
  g.counts = count_statuses(records);
  return g;
}

}  // namespace cdpr::studies
