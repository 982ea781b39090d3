// The surrogate rule for robots whose equilibrium holds every cable (a rigid platform, or a
// point mass under --cables all): no set is chosen, so each cell has one equilibrium. It is
// solved once at every node of a lattice crowded towards the box's faces
// (studies/index/graded_box.hpp: where one more cable goes slack, the errors climb in a thin
// layer along the walls), and the error and orientation error are integrated, with the volume
// the lattice's coordinates map to, by the trapezoid rule on the nodes. Why not Simpson's:
// the mapped integrand vanishes with its slope at the faces, so the trapezoid rule is as
// accurate on its smooth parts, and inside the box, where a cable goes slack the platform
// swings in layers a few decimetres thick that no lattice of this size resolves; Simpson's
// rule, 4/3 of the trapezoid rule less 1/3 of it on every other node, adds the coarser
// lattice's larger error there (on CoGiRo, 2-3 times the trapezoid rule's).
// The tension limits (MODEL.md §8-9) are applied to every cable's tension, continuous across
// the cell and interpolated by the quadratic on its 27 nodes, at quasi-random points of the
// cell, so that the edge of the feasible region falls where the model puts it; a cell whose
// interpolated tensions provably stay within the limits needs no points. Cells with a node
// where the equilibrium is unknown or unusable (outside the frame, inaccessible, not
// converged, unstable) take the rule on the feasible nodes' records. The same rule on the
// cells of twice the size (every other node) estimates the error.
#include <algorithm>
#include <cmath>
#include <limits>

#include "core/tension_limits.hpp"
#include "studies/index/cell_sums.hpp"
#include "studies/index/global_index.hpp"
#include "studies/index/graded_box.hpp"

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
  EveryCableIntegrator(const StudyContext& ctx, const GradedBox& graded, const core::GridSpec& lattice,
                       const std::vector<AllCableRecord>& records, int samples)
      : robot_(ctx.robot), model_(ctx.options.model), rigid_(ctx.robot.rigid_platform()), frame_(ctx.robot),
        graded_(graded), lattice_(lattice), records_(records), trapezoid_(trapezoid_weights()), samples_(samples) {
    jacobian_.reserve(lattice.size());
    for (std::size_t node = 0; node < lattice.size(); ++node) jacobian_.push_back(graded.jacobian(lattice.node(node)));
  }

  CellSums level(int stride) const {
    return sum_over_cells(lattice_cells(lattice_, stride), [&](const QuadraticCell& c) { return cell(c); });
  }

 private:
  // The values of the cell's 27 nodes, in the order of QuadraticCell::nodes, with their
  // weights in the trapezoid rule (the volume their coordinates map to included).
  struct CellValues {
    std::array<double, 27> error{}, orientation{}, weight{};
    std::vector<std::array<double, 27>> tension;  ///< one per cable
  };

  // `u`: the cell in lattice coordinates.
  CellSums cell(const QuadraticCell& cell) const {
    const core::AxisBox u = cell.box(lattice_);
    const std::array<std::size_t, 27> nodes = cell.nodes(lattice_);
    bool usable = inside_frame(frame_, graded_.image(u));
    for (std::size_t node : nodes) usable = usable && interpolable(records_[node].point.status);
    if (!usable) return trapezoid_of_records(nodes, u);
    const CellValues values = values_at(nodes);
    if (within_limits_everywhere(values)) return whole_cell(values, u);
    return sampled(values, u);
  }

  // The trapezoid rule's weight of a cell's i-th node, the volume its coordinates map to
  // included (per unit of the cell's volume in u).
  double weight(std::size_t i, std::size_t node) const { return trapezoid_[i] * jacobian_[node]; }

  CellValues values_at(const std::array<std::size_t, 27>& nodes) const {
    CellValues v;
    v.tension.resize(static_cast<std::size_t>(robot_.cable_count()));
    for (std::size_t i = 0; i < 27; ++i) {
      const AllCableRecord& r = records_[nodes[i]];
      v.error[i] = r.point.error;
      v.orientation[i] = r.point.orientation_error;
      v.weight[i] = weight(i, nodes[i]);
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

  // The rule on the cell's nodes, every point of the cell feasible.
  CellSums whole_cell(const CellValues& v, const core::AxisBox& u) const {
    CellSums s;
    for (std::size_t i = 0; i < 27; ++i) {
      s.error += v.weight[i] * v.error[i];
      s.orientation += v.weight[i] * v.orientation[i];
      s.feasible += v.weight[i];
    }
    return s.scaled(u.volume());
  }

  // The points' mean over the feasible part, corrected by the feasible fraction f of the
  // points times the rule's difference from the points' mean over the whole cell: the rule
  // where every point is feasible (f = 1), 0 where none is, continuous between, so that a
  // cell a few points find over the limits keeps the rule's accuracy, not the points' noise.
  CellSums sampled(const CellValues& v, const core::AxisBox& u) const {
    CellSums kept, all;  // the points within the limits; every point
    std::vector<double> t(v.tension.size());
    for (std::size_t point = 0; point < samples_.basis.size(); ++point) {
      const std::array<double, 27>& b = samples_.basis[point];
      // A cable cannot push: the interpolant of a tension that falls to 0 dips below it.
      for (std::size_t k = 0; k < t.size(); ++k) t[k] = std::max(0.0, interpolate(b, v.tension[k]));
      const bool within = core::tension_limits_status(robot_, model_, rigid_, t) == core::SetStatus::kConverged;
      const double volume = graded_.jacobian(u.min + samples_.unit[point].cwiseProduct(u.max - u.min));
      const CellSums here{volume * interpolate(b, v.error), volume * interpolate(b, v.orientation), volume};
      all += here;
      if (within) kept += here;
    }
    const double per_point = u.volume() / static_cast<double>(samples_.basis.size());
    if (!(kept.feasible > 0.0)) return {};
    const double fraction = kept.feasible / all.feasible;
    CellSums s = kept.scaled(per_point);
    s += whole_cell(v, u).scaled(fraction);
    s += all.scaled(-fraction * per_point);
    return s;
  }

  CellSums trapezoid_of_records(const std::array<std::size_t, 27>& nodes, const core::AxisBox& u) const {
    CellSums s;
    for (std::size_t i = 0; i < 27; ++i) {
      const PointRecord& r = records_[nodes[i]].point;
      if (!r.feasible()) continue;
      const double w = weight(i, nodes[i]);
      s.error += w * r.error;
      s.orientation += w * r.orientation_error;
      s.feasible += w;
    }
    return s.scaled(u.volume());
  }

  const core::Robot& robot_;
  const core::ModelOptions& model_;
  bool rigid_;
  core::Frame frame_;
  const GradedBox& graded_;
  const core::GridSpec& lattice_;
  const std::vector<AllCableRecord>& records_;
  std::array<double, 27> trapezoid_;
  std::vector<double> jacobian_;  ///< the volume each node's coordinates map to, per unit of u^3
  CellSamples samples_;
};

}  // namespace

GlobalIndex every_cable_surrogate_index(const StudyContext& ctx, const core::AxisBox& box,
                                        const IndexSettings& settings, const std::string& name) {
  validate(settings);
  const GradedBox graded(box);
  const core::GridSpec lattice = surrogate_lattice(unit_box(), settings.cells);
  std::vector<core::Vec3> points;
  points.reserve(lattice.size());
  for (std::size_t node = 0; node < lattice.size(); ++node) points.push_back(graded.position(lattice.node(node)));
  const std::vector<AllCableRecord> records = ctx.evaluate_every_cable(name, points);
  const EveryCableIntegrator integrator(ctx, graded, lattice, records, settings.samples);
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
