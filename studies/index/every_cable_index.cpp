// The surrogate rule for robots whose equilibrium holds every cable (a rigid platform, or a
// point mass under --cables all): no set is chosen, so each cell has one equilibrium to
// interpolate. It is solved once at every lattice node; the error, the orientation error and
// every cable's tension, continuous across the cell (a cable going slack bends them, it does
// not break them), are interpolated; the tension limits (MODEL.md §8-9) are applied to the
// interpolated tensions at quasi-random points of the cell, so that the edge of the feasible
// region falls where the model puts it. A cell whose interpolated tensions provably stay
// within the limits needs no points: Simpson's rule integrates its interpolants exactly.
// Cells with a node where the equilibrium is unknown or unusable (outside the frame,
// inaccessible, not converged, unstable) take the tensor Simpson rule on the nodes' records.
// The same rule on the cells of twice the size estimates the error.
#include <algorithm>
#include <cmath>
#include <limits>

#include "core/tension_limits.hpp"
#include "studies/index/cell_sums.hpp"
#include "studies/index/global_index.hpp"

namespace cdpr::studies {

namespace {

// An equilibrium whose values can be interpolated: found, stable where that is checked, on
// the desired branch; only its tensions may break the limits.
bool interpolable(PointStatus status) {
  switch (status) {
    case PointStatus::kConverged:
    case PointStatus::kOverTension:
    case PointStatus::kSlack: return true;
    case PointStatus::kNotConverged:
    case PointStatus::kInaccessible:
    case PointStatus::kOutsideFrame:
    case PointStatus::kUnstable: return false;
  }
  return false;
}

class EveryCableIntegrator {
 public:
  EveryCableIntegrator(const StudyContext& ctx, const core::GridSpec& lattice, const std::vector<AllCableRecord>& records,
                       int samples)
      : robot_(ctx.robot), model_(ctx.options.model), rigid_(ctx.robot.rigid_platform()), frame_(ctx.robot),
        lattice_(lattice), records_(records), simpson_(simpson_weights()), samples_(samples) {}

  CellSums level(int stride) const {
    return sum_over_cells(lattice_cells(lattice_, stride), [&](const QuadraticCell& c) { return cell(c); });
  }

 private:
  // The values of the cell's 27 nodes, in the order of QuadraticCell::nodes.
  struct CellValues {
    std::array<double, 27> error{}, orientation{};
    std::vector<std::array<double, 27>> tension;  ///< one per cable
  };

  CellSums cell(const QuadraticCell& cell) const {
    const core::AxisBox box = cell.box(lattice_);
    const std::array<std::size_t, 27> nodes = cell.nodes(lattice_);
    bool usable = inside_frame(frame_, box);
    for (std::size_t node : nodes) usable = usable && interpolable(records_[node].point.status);
    if (!usable) return simpson_of_records(nodes, box);
    const CellValues values = values_at(nodes);
    if (within_limits_everywhere(values)) return exact(values, box);
    return sampled(values, box);
  }

  CellValues values_at(const std::array<std::size_t, 27>& nodes) const {
    CellValues v;
    v.tension.resize(static_cast<std::size_t>(robot_.cable_count()));
    for (std::size_t i = 0; i < 27; ++i) {
      const AllCableRecord& r = records_[nodes[i]];
      v.error[i] = r.point.error;
      v.orientation[i] = r.point.orientation_error;
      for (std::size_t k = 0; k < v.tension.size(); ++k) v.tension[k][i] = r.tensions[k];
    }
    return v;
  }

  // The interpolated tensions, bounded over the whole cell, pass the limits everywhere.
  bool within_limits_everywhere(const CellValues& v) const {
    for (const std::array<double, 27>& t : v.tension) {
      const auto [lo, hi] = interpolant_bounds(t);
      const double bounds[] = {std::max(0.0, lo), hi};
      if (core::tension_limits_status(robot_, model_, rigid_, bounds) != core::SetStatus::kConverged) return false;
    }
    return true;
  }

  CellSums exact(const CellValues& v, const core::AxisBox& box) const {
    CellSums s{0.0, 0.0, 1.0};
    for (std::size_t i = 0; i < 27; ++i) {
      s.error += simpson_[i] * v.error[i];
      s.orientation += simpson_[i] * v.orientation[i];
    }
    return s.scaled(box.volume());
  }

  CellSums sampled(const CellValues& v, const core::AxisBox& box) const {
    CellSums s;
    std::vector<double> t(v.tension.size());
    for (const std::array<double, 27>& b : samples_.basis) {
      // A cable cannot push: the interpolant of a tension that falls to 0 dips below it.
      for (std::size_t k = 0; k < t.size(); ++k) t[k] = std::max(0.0, interpolate(b, v.tension[k]));
      if (core::tension_limits_status(robot_, model_, rigid_, t) != core::SetStatus::kConverged) continue;
      s.error += interpolate(b, v.error);
      s.orientation += interpolate(b, v.orientation);
      s.feasible += 1.0;
    }
    return s.scaled(box.volume() / static_cast<double>(samples_.basis.size()));
  }

  CellSums simpson_of_records(const std::array<std::size_t, 27>& nodes, const core::AxisBox& box) const {
    CellSums s;
    for (std::size_t i = 0; i < 27; ++i) {
      const PointRecord& r = records_[nodes[i]].point;
      if (!r.feasible()) continue;
      s.error += simpson_[i] * r.error;
      s.orientation += simpson_[i] * r.orientation_error;
      s.feasible += simpson_[i];
    }
    return s.scaled(box.volume());
  }

  const core::Robot& robot_;
  const core::ModelOptions& model_;
  bool rigid_;
  core::Frame frame_;
  const core::GridSpec& lattice_;
  const std::vector<AllCableRecord>& records_;
  std::array<double, 27> simpson_;
  CellSamples samples_;
};

}  // namespace

GlobalIndex every_cable_surrogate_index(const StudyContext& ctx, const core::AxisBox& box,
                                        const IndexSettings& settings, const std::string& name) {
  validate(settings);
  const core::GridSpec lattice = surrogate_lattice(box, settings.cells);
  const std::vector<AllCableRecord> records = ctx.evaluate_every_cable(name, lattice.nodes());
  const EveryCableIntegrator integrator(ctx, lattice, records, settings.samples);
  const CellSums fine = integrator.level(kFineStride);
  const CellSums coarse = integrator.level(kCoarseStride);
  std::vector<PointRecord> nodes;
  nodes.reserve(records.size());
  for (const AllCableRecord& r : records) nodes.push_back(r.point);
  GlobalIndex g = surrogate_result(fine, coarse, box, nodes, ctx.robot.rigid_platform());
  for (const PointRecord& r : nodes) g.solves += r.status != PointStatus::kOutsideFrame;
  g.set_solves = g.solves;
  return g;
}

}  // namespace cdpr::studies
