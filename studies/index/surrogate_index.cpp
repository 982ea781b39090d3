// The surrogate rule: the index as an integral. Every cable set a cell may use is solved at
// the cell's 27 nodes; its error and tensions, smooth within the cell, are interpolated;
// feasibility and the choice of the set (MODEL.md §5-6) are applied to the interpolants at
// quasi-random points of the cell, so that the kinks and jumps where the chosen set
// switches fall where the model puts them, not on the nodes. A cell that one set covers
// and keeps feasible throughout needs no points: Simpson's rule integrates its interpolant
// exactly. The same rule on the cells of twice the size (every other node) estimates the
// error.
#include <algorithm>
#include <cmath>
#include <limits>

#include "core/three_cable/cable_sets.hpp"
#include "core/robot/frame.hpp"
#include "studies/index/cell_sums.hpp"
#include "studies/index/global_index.hpp"

namespace cdpr::studies {

namespace {

// The robot's cable sets, and the index of each.
class SetIndex {
 public:
  explicit SetIndex(const core::Robot& robot)
      : sets_(core::all_cable_sets(robot)), m_(robot.cable_count()),
        table_(static_cast<std::size_t>(m_ * m_ * m_), -1) {
    for (std::size_t s = 0; s < sets_.size(); ++s) table_[key(sets_[s])] = static_cast<int>(s);
  }
  const std::vector<core::CableSet>& sets() const { return sets_; }
  std::size_t size() const { return sets_.size(); }
  int of(const core::CableSet& set) const { return table_[key(set)]; }

 private:
  std::size_t key(const core::CableSet& s) const { return static_cast<std::size_t>(s[0] + m_ * (s[1] + m_ * s[2])); }
  std::vector<core::CableSet> sets_;
  int m_;
  std::vector<int> table_;
};

// The sets that are candidates somewhere in the top view of a cell.
std::vector<int> cell_sets(const core::Robot& robot, const SetIndex& sets, const core::AxisBox& cell) {
  std::vector<int> out;
  for (std::size_t s = 0; s < sets.size(); ++s) {
    if (core::candidate_in_rectangle(robot, sets.sets()[s], cell.min.head<2>(), cell.max.head<2>())) {
      out.push_back(static_cast<int>(s));
    }
  }
  return out;
}

// The lattice with every needed (node, set) pair solved, and the chosen set of every node.
struct SolvedLattice {
  core::GridSpec lattice;
  std::vector<std::int32_t> slot;        ///< node * sets + set: index into results, or -1
  std::vector<core::SetResult> results;  ///< one per (node, set) solved
  std::vector<PointRecord> nodes;        ///< as evaluate_point reports each node
  std::size_t solved_nodes = 0;
};

// The node's record as evaluate_point makes it: its candidates in order, the feasible one of
// smallest error chosen.
PointRecord node_record(const core::Robot& robot, const SetIndex& sets, const SolvedLattice& solved,
                        std::size_t node) {
  core::PointResult point;
  point.p_des = solved.lattice.node(node);
  core::for_each_candidate_set(robot, point.p_des, [&](const core::CableSet& set) {
    const std::int32_t slot = solved.slot[node * sets.size() + static_cast<std::size_t>(sets.of(set))];
    if (slot < 0) throw std::logic_error("surrogate index: a node's candidate set was not solved");
    point.candidates.push_back(solved.results[static_cast<std::size_t>(slot)]);
    const core::SetResult& added = point.candidates.back();
    if (core::better_candidate(added, point.best < 0 ? nullptr : &point.candidates[point.best])) {
      point.best = static_cast<int>(point.candidates.size()) - 1;
    }
  });
  return make_record(point);
}

SolvedLattice solve_lattice(const StudyContext& ctx, const core::AxisBox& box, int cells, const SetIndex& sets,
                            const std::string& name) {
  SolvedLattice solved;
  solved.lattice = surrogate_lattice(box, cells);
  const core::Frame frame(ctx.robot);
  const std::size_t nodes = solved.lattice.size(), set_count = sets.size();
  std::vector<std::uint8_t> needed(nodes * set_count, 0);
  for (int stride : {kFineStride, kCoarseStride}) {
    for (const QuadraticCell& cell : lattice_cells(solved.lattice, stride)) {
      const std::vector<int> used = cell_sets(ctx.robot, sets, cell.box(solved.lattice));
      for (std::size_t node : cell.nodes(solved.lattice)) {
        for (int s : used) needed[node * set_count + static_cast<std::size_t>(s)] = 1;
      }
    }
  }
  std::vector<SetJob> jobs;
  solved.slot.assign(nodes * set_count, -1);
  for (std::size_t node = 0; node < nodes; ++node) {
    const core::Vec3 p = solved.lattice.node(node);
    if (!frame.contains(p)) continue;
    bool any = false;
    for (std::size_t s = 0; s < set_count; ++s) {
      if (!needed[node * set_count + s]) continue;
      solved.slot[node * set_count + s] = static_cast<std::int32_t>(jobs.size());
      jobs.push_back({p, sets.sets()[s]});
      any = true;
    }
    solved.solved_nodes += any;
  }
  const std::vector<SetRecord> records = ctx.evaluate_sets(name, jobs);
  solved.results.reserve(records.size());
  for (const SetRecord& r : records) solved.results.push_back(to_set_result(r));
  solved.nodes.resize(nodes);
  for (std::size_t node = 0; node < nodes; ++node) {
    const core::Vec3 p = solved.lattice.node(node);
    solved.nodes[node] = frame.contains(p) ? node_record(ctx.robot, sets, solved, node) : outside_frame_record(p);
  }
  return solved;
}

// The rule on the cells of one stride.
class SurrogateIntegrator {
 public:
  SurrogateIntegrator(const StudyContext& ctx, const SetIndex& sets, const SolvedLattice& solved, int samples)
      : robot_(ctx.robot), options_(ctx.options), frame_(ctx.robot), sets_(sets), solved_(solved),
        simpson_(simpson_weights()), samples_(samples) {}

  // Sums over every cell of the stride, in a fixed order: the same bits whatever the threads.
  CellSums level(int stride) const {
    return sum_over_cells(lattice_cells(solved_.lattice, stride), [&](const QuadraticCell& c) { return cell(c); });
  }

 private:
  // One set's interpolation data on a cell: error and checked tensions at the 27 nodes.
  struct SetValues {
    int set = -1;
    /// The nodes' error (column 0) and checked tensions (columns 1-3), for interpolate4.
    Interpolants at_nodes = Interpolants::Zero();
    /// Column k of at_nodes: 0 the error, 1-3 the tensions.
    std::array<double, 27> column(Eigen::Index k) const {
      std::array<double, 27> c;
      for (std::size_t i = 0; i < 27; ++i) c[i] = at_nodes(static_cast<Eigen::Index>(i), k);
      return c;
    }
    bool candidate_everywhere = false;  ///< a candidate at every point of the cell
    bool feasible_everywhere = false;   ///< its interpolated tensions pass the limits throughout
  };

  CellSums cell(const QuadraticCell& cell) const {
    const core::AxisBox box = cell.box(solved_.lattice);
    const std::array<std::size_t, 27> nodes = cell.nodes(solved_.lattice);
    std::vector<SetValues> values;
    for (int s : cell_sets(robot_, sets_, box)) {
      SetValues v;
      v.set = s;
      for (std::size_t i = 0; i < 27; ++i) {
        const std::int32_t slot = solved_.slot[nodes[i] * sets_.size() + static_cast<std::size_t>(s)];
        if (slot < 0 || !solved(solved_.results[static_cast<std::size_t>(slot)])) return simpson(nodes, box);
        const core::SetResult& r = solved_.results[static_cast<std::size_t>(slot)];
        const auto row = static_cast<Eigen::Index>(i);
        v.at_nodes(row, 0) = r.error;
        for (int k = 0; k < 3; ++k) v.at_nodes(row, k + 1) = r.checked_tensions[k];
      }
      v.candidate_everywhere = candidate_everywhere(sets_.sets()[static_cast<std::size_t>(s)], box);
      v.feasible_everywhere = feasible_everywhere(v);
      values.push_back(v);
    }
    const bool inside = inside_frame(frame_, box);
    if (inside) {
      if (const SetValues* everywhere = chosen_everywhere(values)) return exact(*everywhere, box);
    }
    return sampled(values, box, inside);
  }

  // The set every point of the cell chooses, when the bounds prove it: every set of the cell
  // is a candidate and feasible throughout, and one has the smaller error throughout.
  static const SetValues* chosen_everywhere(const std::vector<SetValues>& values) {
    for (const SetValues& v : values) {
      if (!v.candidate_everywhere || !v.feasible_everywhere) return nullptr;
    }
    for (const SetValues& v : values) {
      bool smallest = true;
      for (const SetValues& other : values) {
        if (&other == &v) continue;
        std::array<double, 27> difference;
        for (Eigen::Index i = 0; i < 27; ++i) difference[static_cast<std::size_t>(i)] = v.at_nodes(i, 0) - other.at_nodes(i, 0);
        smallest = smallest && interpolant_bounds(difference).second < 0.0;
      }
      if (smallest) return &v;
    }
    return nullptr;
  }

  // The set is a candidate at the cell's four top-view corners: its triangle, convex, holds
  // the whole cell.
  bool candidate_everywhere(const core::CableSet& set, const core::AxisBox& box) const {
    for (int corner = 0; corner < 4; ++corner) {
      const core::Vec3 p((corner & 1) ? box.max.x() : box.min.x(), (corner & 2) ? box.max.y() : box.min.y(), box.min.z());
      bool found = false;
      core::for_each_candidate_set(robot_, p, [&](const core::CableSet& s) { found |= s == set; });
      if (!found) return false;
    }
    return true;
  }

  // The interpolated tensions, bounded over the whole cell, pass the limits everywhere.
  bool feasible_everywhere(const SetValues& v) const {
    for (int k = 0; k < 3; ++k) {
      const auto [lo, hi] = interpolant_bounds(v.column(k + 1));
      if (hi > robot_.cable.max_tension) return false;
      if (options_.model.strict && !(lo > 0.0)) return false;
    }
    return true;
  }

  // One set chosen everywhere: the Simpson rule integrates its interpolant exactly.
  CellSums exact(const SetValues& v, const core::AxisBox& box) const {
    double error = 0.0;
    for (std::size_t i = 0; i < 27; ++i) error += simpson_[i] * v.at_nodes(static_cast<Eigen::Index>(i), 0);
    return {error * box.volume(), 0.0, box.volume()};
  }

  // Where a set the cell may use was not solved at one of its nodes (or a node lies outside
  // the frame), the interpolants are unknown: the tensor Simpson rule on the nodes' records.
  CellSums simpson(const std::array<std::size_t, 27>& nodes, const core::AxisBox& box) const {
    CellSums s;
    for (std::size_t i = 0; i < 27; ++i) {
      const PointRecord& r = solved_.nodes[nodes[i]];
      if (!r.feasible()) continue;
      s.error += simpson_[i] * r.error;
      s.feasible += simpson_[i];
    }
    return s.scaled(box.volume());
  }

  CellSums sampled(const std::vector<SetValues>& values, const core::AxisBox& box, bool inside) const {
    // When every set is a candidate throughout, the candidates at a point are the cell's sets.
    const bool same_candidates =
        std::all_of(values.begin(), values.end(), [](const SetValues& v) { return v.candidate_everywhere; });
    double error_sum = 0.0, feasible_count = 0.0;
    const core::Vec3 size = box.max - box.min;
    for (std::size_t j = 0; j < samples_.unit.size(); ++j) {
      const core::Vec3 p = box.min + size.cwiseProduct(samples_.unit[j]);
      if (!inside && !frame_.contains(p)) continue;
      const std::array<double, 27>& b = samples_.basis[j];
      double best = std::numeric_limits<double>::infinity();
      const auto offer = [&](const SetValues& v) {
        if (v.feasible_everywhere) {
          best = std::min(best, interpolate_first(b, v.at_nodes));
          return;
        }
        const Eigen::Vector4d at = interpolate4(b, v.at_nodes);
        if (feasible(at.tail<3>())) best = std::min(best, at[0]);
      };
      if (same_candidates) {
        for (const SetValues& v : values) offer(v);
      } else {
        core::for_each_candidate_set(robot_, p, [&](const core::CableSet& set) {
          const int s = sets_.of(set);
          const auto v = std::find_if(values.begin(), values.end(), [&](const SetValues& x) { return x.set == s; });
          if (v != values.end()) offer(*v);  // else a candidate only within the edge tolerance of the cell
        });
      }
      if (std::isinf(best)) continue;
      error_sum += best;
      feasible_count += 1.0;
    }
    const double weight = box.volume() / static_cast<double>(samples_.unit.size());
    return {error_sum * weight, 0.0, feasible_count * weight};
  }


  // The tension limits of evaluate_set, on interpolated tensions.
  bool feasible(const core::Vec3& t) const {
    if (t.maxCoeff() > robot_.cable.max_tension) return false;
    return !options_.model.strict || t.minCoeff() > 0.0;
  }

  const core::Robot& robot_;
  const core::EvaluationOptions& options_;
  core::Frame frame_;
  const SetIndex& sets_;
  const SolvedLattice& solved_;
  std::array<double, 27> simpson_;
  CellSamples samples_;
};

}  // namespace

GlobalIndex surrogate_index(const StudyContext& ctx, const core::AxisBox& box, const IndexSettings& settings,
                            const std::string& name) {
  validate(settings);
  const SetIndex sets(ctx.robot);
  const SolvedLattice solved = solve_lattice(ctx, box, settings.cells, sets, name);
  const SurrogateIntegrator integrator(ctx, sets, solved, settings.samples);
  const CellSums fine = integrator.level(kFineStride);
  const CellSums coarse = integrator.level(kCoarseStride);
  GlobalIndex g = surrogate_result(fine, coarse, box, solved.nodes, false);
  g.solves = solved.solved_nodes;
  g.set_solves = solved.results.size();
  return g;
}

}  // namespace cdpr::studies
