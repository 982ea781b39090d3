#include "studies/index/cell_sums.hpp"

#include <cmath>
#include <limits>

#include "sensitivity/sobol_points.hpp"

namespace cdpr::studies {

double CellSums::mean_error() const {
  return feasible > 0.0 ? error / feasible : std::numeric_limits<double>::quiet_NaN();
}

double CellSums::mean_orientation() const {
  return feasible > 0.0 ? orientation / feasible : std::numeric_limits<double>::quiet_NaN();
}

CellSamples::CellSamples(int samples) {
  const Eigen::MatrixXd u = sensitivity::sobol_points(static_cast<std::size_t>(samples), 3);
  for (Eigen::Index i = 0; i < u.rows(); ++i) {
    const core::Vec3 ui(u(i, 0), u(i, 1), u(i, 2));
    unit.push_back(ui);
    basis.push_back(quadratic_basis(ui));
  }
}

GlobalIndex surrogate_result(const CellSums& fine, const CellSums& coarse, const core::AxisBox& box,
                             const std::vector<PointRecord>& nodes, bool orientation) {
  GlobalIndex g;
  g.rule = IndexRule::kSurrogate;
  g.index = fine.mean_error();
  g.error = std::abs(g.index - coarse.mean_error());
  if (orientation) {
    g.orientation_index = fine.mean_orientation();
    g.orientation_index_error = std::abs(g.orientation_index - coarse.mean_orientation());
  }
  g.feasible_fraction = fine.feasible / box.volume();
  for (std::size_t node = 0; node < nodes.size(); ++node) {
    if (nodes[node].feasible()) {
      ++g.feasible;
    } else {
      g.infeasible.push_back(node);
    }
  }
  g.counts = count_statuses(nodes);
  return g;
}

core::GridSpec surrogate_lattice(const core::AxisBox& box, int cells) {
  core::GridSpec lattice;
  lattice.origin = box.min;
  lattice.n = {2 * cells + 1, 2 * cells + 1, 2 * cells + 1};
  lattice.spacing = (box.max - box.min) / (2.0 * cells);
  return lattice;
}

double interpolate(const std::array<double, 27>& basis, const std::array<double, 27>& values) {
  double s = 0.0;
  for (std::size_t i = 0; i < 27; ++i) s += basis[i] * values[i];
  return s;
}

bool inside_frame(const core::Frame& frame, const core::AxisBox& box) {
  for (int corner = 0; corner < 8; ++corner) {
    const core::Vec3 p((corner & 1) ? box.max.x() : box.min.x(), (corner & 2) ? box.max.y() : box.min.y(),
                       (corner & 4) ? box.max.z() : box.min.z());
    if (!frame.contains(p)) return false;
  }
  return true;
}

}  // namespace cdpr::studies
