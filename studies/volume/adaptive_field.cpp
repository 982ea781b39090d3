#include "studies/volume/adaptive_field.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <optional>
#include <stdexcept>

namespace cdpr::studies {

std::optional<double> AdaptiveCheck::volume_error(std::size_t i, double cell_volume) const {
  if (filled == 0) return 0.0;  // every cell solved: the count itself
  if (!(checked_weight > 0.0) || i >= misplaced.size()) return std::nullopt;
  return misplaced[i] / checked_weight * static_cast<double>(filled) * cell_volume;
}

void validate(const AdaptiveRule& rule) {
  if (rule.coarse_level < 1 || rule.coarse_level > 10) {
    throw std::invalid_argument(fmt::format("adaptive volume rule: level = {} must lie in [1, 10]", rule.coarse_level));
  }
  if (!(rule.spread > 0.0) || !(rule.orientation_spread > 0.0)) {
    throw std::invalid_argument(fmt::format("adaptive volume rule: spread = {} m, {} rad must be > 0", rule.spread,
                                            rule.orientation_spread));
  }
}

namespace {

using Index = std::array<int, 3>;

// Corner cells, inclusive: a block of one cell on an axis has lo == hi there.
struct Block {
  Index lo, hi;
  std::size_t cells() const {
    std::size_t n = 1;
    for (int k = 0; k < 3; ++k) n *= static_cast<std::size_t>(hi[k] - lo[k] + 1);
    return n;
  }
  bool single_steps() const { return hi[0] - lo[0] <= 1 && hi[1] - lo[1] <= 1 && hi[2] - lo[2] <= 1; }
  Index corner(int c) const { return {c & 1 ? hi[0] : lo[0], c & 2 ? hi[1] : lo[1], c & 4 ? hi[2] : lo[2]}; }
  Index centre() const { return {(lo[0] + hi[0]) / 2, (lo[1] + hi[1]) / 2, (lo[2] + hi[2]) / 2}; }
  /// The centre cell is not a corner: some axis is at least two steps long.
  bool has_centre() const { return !single_steps(); }
  /// Calls f(cell) for every cell of the block, x fastest; stops at the first f that returns false.
  template <typename F>
  bool each_cell(F f) const {
    for (int z = lo[2]; z <= hi[2]; ++z) {
      for (int y = lo[1]; y <= hi[1]; ++y) {
        for (int x = lo[0]; x <= hi[0]; ++x) {
          if (!f(Index{x, y, z})) return false;
        }
      }
    }
    return true;
  }
};

// The records of the listed cells of `grid`, solved as one checkpointed batch.
std::vector<PointRecord> solve_cells(const StudyContext& ctx, const std::string& name, const core::GridSpec& grid,
                                     const std::vector<std::size_t>& cells) {
  std::vector<core::Vec3> points;
  points.reserve(cells.size());
  for (std::size_t i : cells) points.push_back(grid.node(i));
  return ctx.evaluate(name, points);
}

// The grid's cells with the record of each solved one.
class Lattice {
 public:
  explicit Lattice(const core::GridSpec& grid) : grid_(grid), slot_(grid.size(), kUnsolved) {}

  std::size_t index(const Index& c) const { return grid_.index(c[0], c[1], c[2]); }
  bool solved(const Index& c) const { return slot_[index(c)] >= 0; }
  const PointRecord& at(const Index& c) const { return records_[static_cast<std::size_t>(slot_[index(c)])]; }

  // Solves the corners of the blocks not solved yet, as one batch.
  void solve_corners(const StudyContext& ctx, const std::string& name, const std::vector<Block>& blocks) {
    std::vector<std::size_t> cells;
    for (const Block& b : blocks) {
      for (int c = 0; c < 8; ++c) queue(index(b.corner(c)), &cells);
    }
    solve(ctx, name, cells);
  }

  void solve_centres(const StudyContext& ctx, const std::string& name, const std::vector<Block>& blocks) {
    std::vector<std::size_t> cells;
    for (const Block& b : blocks) queue(index(b.centre()), &cells);
    solve(ctx, name, cells);
  }

  void solve(const StudyContext& ctx, const std::string& name, const std::vector<std::size_t>& cells) {
    if (cells.empty()) return;
    const std::vector<PointRecord> records = solve_cells(ctx, name, grid_, cells);
    for (std::size_t n = 0; n < cells.size(); ++n) {
      slot_[cells[n]] = static_cast<std::int64_t>(records_.size());
      records_.push_back(records[n]);
    }
  }

  // Adds the cell to `cells` once, unless it is solved.
  void queue(std::size_t i, std::vector<std::size_t>* cells) {
    if (slot_[i] != kUnsolved) return;
    slot_[i] = kQueued;
    cells->push_back(i);
  }

  // The solved records in grid order.
  std::vector<PointRecord> records_in_grid_order() const {
    std::vector<PointRecord> out;
    out.reserve(records_.size());
    for (std::int64_t slot : slot_) {
      if (slot >= 0) out.push_back(records_[static_cast<std::size_t>(slot)]);
    }
    return out;
  }

 private:
  static constexpr std::int64_t kUnsolved = -1, kQueued = -2;
  core::GridSpec grid_;
  std::vector<std::int64_t> slot_;
  std::vector<PointRecord> records_;
};

std::vector<int> block_corners(int n, int step) {
  std::vector<int> corners;
  for (int i = 0; i < n - 1; i += step) corners.push_back(i);
  corners.push_back(n - 1);
  return corners;
}

std::vector<Block> coarse_blocks(const std::array<int, 3>& n, int step) {
  std::array<std::vector<int>, 3> c;
  for (int k = 0; k < 3; ++k) c[k] = block_corners(n[k], step);
  auto ranges = [&](int k) { return std::max<std::size_t>(1, c[k].size() - 1); };
  auto range = [&](int k, std::size_t i) {
    return c[k].size() == 1 ? std::pair{c[k][0], c[k][0]} : std::pair{c[k][i], c[k][i + 1]};
  };
  std::vector<Block> blocks;
  for (std::size_t z = 0; z < ranges(2); ++z) {
    for (std::size_t y = 0; y < ranges(1); ++y) {
      for (std::size_t x = 0; x < ranges(0); ++x) {
        Block b;
        std::tie(b.lo[0], b.hi[0]) = range(0, x);
        std::tie(b.lo[1], b.hi[1]) = range(1, y);
        std::tie(b.lo[2], b.hi[2]) = range(2, z);
        blocks.push_back(b);
      }
    }
  }
  return blocks;
}

// Halves every axis longer than one step.
void split(const Block& b, std::vector<Block>* out) {
  std::array<std::vector<std::pair<int, int>>, 3> halves;
  for (int k = 0; k < 3; ++k) {
    const int mid = (b.lo[k] + b.hi[k]) / 2;
    if (b.hi[k] - b.lo[k] >= 2) {
      halves[k] = {{b.lo[k], mid}, {mid, b.hi[k]}};
    } else {
      halves[k] = {{b.lo[k], b.hi[k]}};
    }
  }
  for (const auto& [z0, z1] : halves[2]) {
    for (const auto& [y0, y1] : halves[1]) {
      for (const auto& [x0, x1] : halves[0]) out->push_back(Block{{x0, y0, z0}, {x1, y1, z1}});
    }
  }
}

bool same_side(double a, double b, const std::vector<double>& limits) {
  for (double limit : limits) {
    if ((a <= limit) != (b <= limit)) return false;
  }
  return true;
}

// The cells agree: one status and one cable set (where the chosen set switches the error has a
// kink and feasibility thin slivers), and when feasible every limit on the same side and a
// small spread.
bool agree(const std::vector<const PointRecord*>& cells, const AdaptiveRule& rule) {
  const PointRecord& first = *cells.front();
  double lo = first.error, hi = first.error, o_lo = first.orientation_error, o_hi = first.orientation_error;
  for (const PointRecord* r : cells) {
    if (r->status != first.status || r->pushing() != first.pushing() || r->set != first.set) return false;
    if (!first.feasible()) continue;
    if (!same_side(r->error, first.error, rule.limits) ||
        !same_side(r->orientation_error, first.orientation_error, rule.orientation_limits)) {
      return false;
    }
    lo = std::min(lo, r->error), hi = std::max(hi, r->error);
    o_lo = std::min(o_lo, r->orientation_error), o_hi = std::max(o_hi, r->orientation_error);
  }
  return !first.feasible() || (hi - lo <= rule.spread && o_hi - o_lo <= rule.orientation_spread);
}

std::vector<const PointRecord*> corner_records(const Lattice& lattice, const Block& b) {
  std::vector<const PointRecord*> cells;
  for (int c = 0; c < 8; ++c) cells.push_back(&lattice.at(b.corner(c)));
  return cells;
}

// The block's position of cell c, per axis in [0, 1] (0 on an axis one cell thick).
std::array<double, 3> position(const Block& b, const Index& c) {
  std::array<double, 3> t{};
  for (int k = 0; k < 3; ++k) t[k] = b.hi[k] == b.lo[k] ? 0.0 : double(c[k] - b.lo[k]) / double(b.hi[k] - b.lo[k]);
  return t;
}

// A product of hats, 1 at the block's centre cell and 0 at its corners: the trilinear fill
// corrected by it takes the solved centre's error (a convex error is no longer overestimated).
double bubble(const Block& b, const std::array<double, 3>& t) {
  const std::array<double, 3> m = position(b, b.centre());
  double w = 1.0;
  for (int k = 0; k < 3; ++k) {
    if (b.hi[k] - b.lo[k] >= 2) {
      w *= t[k] * (1.0 - t[k]) / (m[k] * (1.0 - m[k]));
    } else if (b.hi[k] - b.lo[k] == 1) {
      w *= 1.0 - t[k];  // the centre lies on the block's lower face on this axis
    }
  }
  return w;
}

// The fill of one leaf: its corners' errors, trilinear, corrected by the bubble that takes the
// solved centre's error; read once per leaf, not once per cell.
class LeafFill {
 public:
  LeafFill(const Lattice& lattice, const Block& b) : block_(b), base_(solved_value(lattice.at(b.corner(0)))) {
    base_.solved = false;
    for (int corner = 0; corner < 8; ++corner) {
      const PointRecord& r = lattice.at(b.corner(corner));
      error_[corner] = r.error, orientation_[corner] = r.orientation_error;
    }
    if (b.has_centre() && lattice.solved(b.centre())) {
      const PointRecord& centre = lattice.at(b.centre());
      const auto [error, orientation] = trilinear(position(b, b.centre()));
      centre_gap_ = {centre.error - error, centre.orientation_error - orientation};
      has_centre_ = true;
    }
  }

  CellValue value(const Index& c) const {
    CellValue v = base_;
    const std::array<double, 3> t = position(block_, c);
    std::tie(v.error, v.orientation_error) = trilinear(t);
    if (has_centre_) {
      const double w = bubble(block_, t);
      v.error += w * centre_gap_.first;
      v.orientation_error += w * centre_gap_.second;
    }
    return v;
  }

 private:
  std::pair<double, double> trilinear(const std::array<double, 3>& t) const {
    double error = 0.0, orientation = 0.0;
    for (int corner = 0; corner < 8; ++corner) {
      double w = 1.0;
      for (int k = 0; k < 3; ++k) w *= (corner >> k) & 1 ? t[k] : 1.0 - t[k];
      error += w * error_[corner];
      orientation += w * orientation_[corner];
    }
    return {error, orientation};
  }

  Block block_;
  CellValue base_;
  std::array<double, 8> error_{}, orientation_{};
  std::pair<double, double> centre_gap_{0.0, 0.0};
  bool has_centre_ = false;
};

// Every cell from its leaf: solved cells as solved; larger leaves first, so that on a face two
// leaves share the smaller one's (finer) fill stands. `owner` receives the leaf that filled each
// cell (-1: solved).
std::vector<CellValue> fill(const Lattice& lattice, const std::vector<Block>& leaves, std::size_t size,
                            std::vector<std::int64_t>* owner) {
  std::vector<std::size_t> order(leaves.size());
  for (std::size_t i = 0; i < order.size(); ++i) order[i] = i;
  std::stable_sort(order.begin(), order.end(),
                   [&](std::size_t a, std::size_t b) { return leaves[a].cells() > leaves[b].cells(); });
  std::vector<CellValue> values(size);
  owner->assign(size, -1);
  for (std::size_t leaf : order) {
    const Block& b = leaves[leaf];
    const LeafFill leaf_fill(lattice, b);
    b.each_cell([&](const Index& c) {
      const std::size_t i = lattice.index(c);
      if (lattice.solved(c)) {
        values[i] = solved_value(lattice.at(c));
      } else {
        values[i] = leaf_fill.value(c);
        (*owner)[i] = static_cast<std::int64_t>(leaf);
      }
      return true;
    });
  }
  return values;
}

// Every cell of a block lies outside the frame (its nine solved cells saying so does not prove
// it: a corner of a triangular frame can reach into the block between them).
bool all_outside(const core::Frame& frame, const core::GridSpec& grid, const Block& b) {
  return b.each_cell([&](const Index& c) { return !frame.contains(grid.node(c[0], c[1], c[2])); });
}

bool in_limit(const CellValue& v, double error, double limit) { return v.feasible() && error <= limit; }

// The cell each filled leaf is checked at: a quarter of the way in on its long axes (at least
// one step), else one step along its first long axis; none when both are solved.
std::optional<std::size_t> check_cell(const CellField& field, const Block& b) {
  Index quarter = b.lo, edge = b.lo;
  bool edge_set = false;
  for (int k = 0; k < 3; ++k) {
    const int length = b.hi[k] - b.lo[k];
    if (length < 2) continue;
    quarter[k] += std::max(1, length / 4);
    if (!edge_set) edge[k] += 1, edge_set = true;
  }
  for (const Index& c : {quarter, edge}) {
    const std::size_t i = field.grid.index(c[0], c[1], c[2]);
    if (!field.values[i].solved) return i;
  }
  return std::nullopt;
}

// Solves one cell of every filled leaf, compares it with its fill, and weighs a misplaced cell by
// the cells its leaf filled.
AdaptiveCheck check_fill(const StudyContext& ctx, const std::string& name, const CellField& field,
                         const std::vector<Block>& leaves, const std::vector<std::int64_t>& owner,
                         const AdaptiveRule& rule) {
  AdaptiveCheck check;
  std::vector<std::size_t> filled_by(leaves.size(), 0);
  for (std::int64_t leaf : owner) {
    if (leaf >= 0) ++filled_by[static_cast<std::size_t>(leaf)], ++check.filled;
  }
  std::vector<std::size_t> cells, weights;
  for (std::size_t leaf = 0; leaf < leaves.size(); ++leaf) {
    if (filled_by[leaf] == 0) continue;
    if (const std::optional<std::size_t> i = check_cell(field, leaves[leaf])) {
      cells.push_back(*i);
      weights.push_back(filled_by[leaf]);
    }
  }
  check.misplaced.assign(rule.limits.size() + rule.orientation_limits.size() + rule.estimated_limits.size(), 0.0);
  if (cells.empty()) return check;
  const std::vector<PointRecord> records = solve_cells(ctx, name, field.grid, cells);
  check.checked = cells.size();
  for (std::size_t n = 0; n < cells.size(); ++n) {
    const CellValue solved = solved_value(records[n]), &filled = field.values[cells[n]];
    const double w = static_cast<double>(weights[n]);
    check.checked_weight += w;
    check.status_misplaced += solved.status != filled.status;
    std::size_t l = 0;
    const auto compare = [&](const std::vector<double>& limits, ErrorMeasure measure) {
      for (double limit : limits) {
        check.misplaced[l++] += w * (in_limit(solved, solved.measured(measure), limit) !=
                                     in_limit(filled, filled.measured(measure), limit));
      }
    };
    compare(rule.limits, ErrorMeasure::kPosition);
    compare(rule.orientation_limits, ErrorMeasure::kOrientation);
    compare(rule.estimated_limits, ErrorMeasure::kPosition);
    if (solved.feasible() && filled.feasible()) {
      check.max_error_gap = std::max(check.max_error_gap, std::abs(solved.error - filled.error));
      check.max_orientation_gap =
          std::max(check.max_orientation_gap, std::abs(solved.orientation_error - filled.orientation_error));
    }
  }
  return check;
}

}  // namespace

CellField adaptive_field(const StudyContext& ctx, const std::string& name, const core::GridSpec& grid,
                         const AdaptiveRule& rule, AdaptiveCheck* check) {
  validate(rule);
  Lattice lattice(grid);
  const core::Frame frame(ctx.robot);
  std::vector<Block> blocks = coarse_blocks(grid.n, 1 << rule.coarse_level), leaves;
  for (int level = 0; !blocks.empty(); ++level) {
    lattice.solve_corners(ctx, fmt::format("{}_level{}", name, level), blocks);
    std::vector<Block> agreeing, next;
    for (const Block& b : blocks) {
      if (b.single_steps()) {
        leaves.push_back(b);
      } else if (agree(corner_records(lattice, b), rule)) {
        agreeing.push_back(b);
      } else {
        split(b, &next);
      }
    }
    // The centres of the blocks whose corners agree must agree too (they are the children's
    // corners when they do not).
    lattice.solve_centres(ctx, fmt::format("{}_level{}_centres", name, level), agreeing);
    for (const Block& b : agreeing) {
      std::vector<const PointRecord*> cells = corner_records(lattice, b);
      cells.push_back(&lattice.at(b.centre()));
      const bool outside = cells.front()->status == PointStatus::kOutsideFrame;
      if (agree(cells, rule) && (!outside || all_outside(frame, grid, b))) {
        leaves.push_back(b);
      } else {
        split(b, &next);
      }
    }
    blocks = std::move(next);
  }
  CellField field;
  field.grid = grid;
  std::vector<std::int64_t> owner;
  field.values = fill(lattice, leaves, grid.size(), &owner);
  field.records = lattice.records_in_grid_order();
  if (check) *check = check_fill(ctx, name + "_check", field, leaves, owner, rule);
  return field;
}

}  // namespace cdpr::studies
