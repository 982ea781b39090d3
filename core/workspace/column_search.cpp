#include "core/workspace/column_search.hpp"

#include <algorithm>
#include <optional>

namespace cdpr::core {

namespace {

constexpr std::int8_t kUnknown = -1;

// Feasibility of every node asked so far (kUnknown, 0 or 1).
class KnownNodes {
 public:
  explicit KnownNodes(const GridSpec& grid) : grid_(grid), known_(grid.size(), kUnknown) {}
  std::size_t node(int column, int z) const {
    return static_cast<std::size_t>(column) + static_cast<std::size_t>(grid_.n[0]) * grid_.n[1] * z;
  }
  std::int8_t at(int column, int z) const { return known_[node(column, z)]; }
  void set(std::size_t node, std::uint8_t feasible) { known_[node] = static_cast<std::int8_t>(feasible); }

 private:
  const GridSpec& grid_;
  std::vector<std::int8_t> known_;
};

// One end of a column's run, searched outwards from a feasible node `good` towards `dir`:
// first galloping (from `good` while nothing infeasible is known on that side, else from the
// infeasible node `bad`, which is usually the neighbours' end), then bisecting.
class RunEnd {
 public:
  enum class Mode { kFromGood, kFromBad, kBisect };

  // bad: an infeasible node on the `dir` side of good, or nullopt when none is known yet.
  RunEnd(int good, std::optional<int> bad, int dir, int nz, Mode mode)
      : good_(good), bad_(bad), dir_(dir), nz_(nz), mode_(bad ? mode : Mode::kFromGood) {
    if (!bad_ && at_edge(good_)) bad_ = good_ + dir_;  // the virtual node beyond the grid
  }
  bool done() const { return bad_ && std::abs(*bad_ - good_) == 1; }
  int good() const { return good_; }

  int next() const {
    if (mode_ == Mode::kFromGood) return std::clamp(good_ + dir_ * step_, 0, nz_ - 1);
    return galloping_from_bad() ? *bad_ - dir_ * step_ : (good_ + *bad_) / 2;
  }

  void update(int probe, bool feasible) {
    if (mode_ == Mode::kFromGood) {
      if (feasible) {
        good_ = probe;
        step_ *= 2;
        if (at_edge(good_)) bad_ = good_ + dir_;
      } else {
        bad_ = probe;
        mode_ = Mode::kBisect;
      }
    } else if (galloping_from_bad()) {
      if (feasible) {
        good_ = probe;
        mode_ = Mode::kBisect;
      } else {
        bad_ = probe;
        step_ *= 2;
      }
    } else {
      (feasible ? good_ : *bad_) = probe;
    }
  }

 private:
  bool at_edge(int z) const { return dir_ < 0 ? z == 0 : z == nz_ - 1; }
  // The next gallop from bad lies strictly between good and bad (else: bisect).
  bool galloping_from_bad() const { return mode_ == Mode::kFromBad && (*bad_ - dir_ * step_ - good_) * dir_ > 0; }

  int good_;
  std::optional<int> bad_;
  int dir_, nz_;
  Mode mode_;
  int step_ = 1;
};

// A column's search: the predicted ends a <= b, then, as needed, the middle, then a scan;
// then both ends refined.
class ColumnRun {
 public:
  ColumnRun(int column, int a, int b, int nz) : column_(column), a_(a), b_(b), nz_(nz) {}
  /// A column with no prediction: scanned first.
  static ColumnRun scanned(int column, int nz) {
    ColumnRun run(column, 0, nz - 1, nz);
    run.phase_ = Phase::kScan;
    return run;
  }

  int column() const { return column_; }
  bool done() const { return phase_ == Phase::kDone; }
  bool empty() const { return !lo_; }
  int lo() const { return lo_->good(); }
  int hi() const { return hi_->good(); }
  const std::vector<int>& pending() const { return pending_; }

  // Moves as far as the known nodes allow; leaves in pending() the nodes it needs next.
  void advance(const KnownNodes& known) {
    pending_.clear();
    while (pending_.empty() && phase_ != Phase::kDone) step(known);
  }

 private:
  enum class Phase { kEnds, kMiddle, kScan, kRefine, kDone };

  std::int8_t at(const KnownNodes& known, int z) const { return known.at(column_, z); }
  // Adds to pending the unknown ones of `nodes`; true when all are known.
  bool need(const KnownNodes& known, std::initializer_list<int> nodes) {
    for (int z : nodes) {
      if (at(known, z) == kUnknown && std::find(pending_.begin(), pending_.end(), z) == pending_.end()) {
        pending_.push_back(z);
      }
    }
    return pending_.empty();
  }

  void step(const KnownNodes& known) {
    switch (phase_) {
      case Phase::kEnds: return ends(known);
      case Phase::kMiddle: return middle(known);
      case Phase::kScan: return scan(known);
      case Phase::kRefine: return refine(known);
      case Phase::kDone: return;
    }
  }

  void ends(const KnownNodes& known) {
    if (!need(known, {a_, b_})) return;
    const bool fa = at(known, a_) == 1, fb = at(known, b_) == 1;
    if (fa || fb) {
      lo_.emplace(fa ? a_ : b_, fa ? std::nullopt : std::optional<int>(a_), -1, nz_, RunEnd::Mode::kFromBad);
      hi_.emplace(fb ? b_ : a_, fb ? std::nullopt : std::optional<int>(b_), +1, nz_, RunEnd::Mode::kFromBad);
      phase_ = Phase::kRefine;
    } else {
      phase_ = b_ - a_ > 1 ? Phase::kMiddle : Phase::kScan;
    }
  }

  void middle(const KnownNodes& known) {
    const int m = (a_ + b_) / 2;
    if (!need(known, {m})) return;
    if (at(known, m) == 1) {
      lo_.emplace(m, a_, -1, nz_, RunEnd::Mode::kFromBad);
      hi_.emplace(m, b_, +1, nz_, RunEnd::Mode::kFromBad);
      phase_ = Phase::kRefine;
    } else {
      phase_ = Phase::kScan;
    }
  }

  // Every kColumnScanStride-th node and the top one; the run's ends bracketed by the
  // nearest known infeasible nodes.
  void scan(const KnownNodes& known) {
    for (int z = 0; z < nz_; z += kColumnScanStride) need(known, {z});
    need(known, {nz_ - 1});
    if (!pending_.empty()) return;
    int first = -1, last = -1;
    for (int z = 0; z < nz_; ++z) {
      if (at(known, z) != 1) continue;
      if (first < 0) first = z;
      last = z;
    }
    if (first < 0) {
      phase_ = Phase::kDone;
      return;
    }
    lo_.emplace(first, nearest_infeasible(known, first, -1), -1, nz_, RunEnd::Mode::kBisect);
    hi_.emplace(last, nearest_infeasible(known, last, +1), +1, nz_, RunEnd::Mode::kBisect);
    phase_ = Phase::kRefine;
  }

  std::optional<int> nearest_infeasible(const KnownNodes& known, int from, int dir) const {
    for (int z = from + dir; z >= 0 && z < nz_; z += dir) {
      if (at(known, z) == 0) return z;
    }
    return std::nullopt;
  }

  void refine(const KnownNodes& known) {
    for (RunEnd* end : {&*lo_, &*hi_}) {
      while (!end->done()) {
        const int p = end->next();
        const std::int8_t f = at(known, p);
        if (f == kUnknown) {
          pending_.push_back(p);
          break;
        }
        end->update(p, f == 1);
      }
    }
    if (pending_.empty()) phase_ = Phase::kDone;
  }

  int column_, a_, b_, nz_;
  Phase phase_ = Phase::kEnds;
  std::optional<RunEnd> lo_, hi_;
  std::vector<int> pending_;
};

// The search over the rings of columns.
class RingSearch {
 public:
  RingSearch(const GridSpec& grid, const FeasibilityOracle& feasible)
      : grid_(grid), feasible_(feasible), known_(grid), nx_(grid.n[0]), ny_(grid.n[1]), nz_(grid.n[2]),
        state_(static_cast<std::size_t>(nx_ * ny_), State::kUnknown), lo_(state_.size(), 0), hi_(state_.size(), 0) {}

  ColumnSearchResult run(int seed_i, int seed_j) {
    ColumnSearchResult result;
    const int seed = seed_i + nx_ * seed_j;
    std::vector<ColumnRun> ring;
    ring.push_back(ColumnRun::scanned(seed, nz_));
    search(&ring, /*whole=*/true);
    result.seed_found = state_[static_cast<std::size_t>(seed)] == State::kRun;
    std::vector<int> columns = {seed};
    while (!columns.empty()) {
      columns = next_ring(columns);
      ring.clear();
      for (int c : columns) ring.push_back(predicted(c));
      search(&ring, false);
    }
    result.mask.assign(grid_.size(), 0);
    for (std::size_t c = 0; c < state_.size(); ++c) {
      result.columns += state_[c] != State::kUnknown;
      if (state_[c] != State::kRun) continue;
      for (int z = lo_[c]; z <= hi_[c]; ++z) result.mask[known_.node(static_cast<int>(c), z)] = 1;
    }
    result.probes = probes_;
    return result;
  }

 private:
  enum class State : std::uint8_t { kUnknown, kEmpty, kRun };

  // The unsearched neighbours of the ring's columns that hold a run, in column order.
  std::vector<int> next_ring(const std::vector<int>& ring) const {
    std::vector<int> out;
    for (int c : ring) {
      if (state_[static_cast<std::size_t>(c)] != State::kRun) continue;
      for (int n : neighbours(c)) {
        if (state_[static_cast<std::size_t>(n)] == State::kUnknown) out.push_back(n);
      }
    }
    std::sort(out.begin(), out.end());
    out.erase(std::unique(out.begin(), out.end()), out.end());
    return out;
  }

  std::vector<int> neighbours(int c) const {
    const int i = c % nx_, j = c / nx_;
    std::vector<int> out;
    if (i > 0) out.push_back(c - 1);
    if (i + 1 < nx_) out.push_back(c + 1);
    if (j > 0) out.push_back(c - nx_);
    if (j + 1 < ny_) out.push_back(c + nx_);
    return out;
  }

  // The column's predicted run: the rounded mean of its searched neighbours' ends.
  ColumnRun predicted(int c) const {
    int count = 0, lo = 0, hi = 0;
    for (int n : neighbours(c)) {
      if (state_[static_cast<std::size_t>(n)] != State::kRun) continue;
      ++count;
      lo += lo_[static_cast<std::size_t>(n)];
      hi += hi_[static_cast<std::size_t>(n)];
    }
    return {c, (lo + count / 2) / count, (hi + count / 2) / count, nz_};
  }

  // Rounds of probes until every column of the ring is done. whole: probe every node first.
  void search(std::vector<ColumnRun>* ring, bool whole) {
    if (whole) {
      std::vector<std::size_t> nodes;
      for (int z = 0; z < nz_; ++z) nodes.push_back(known_.node(ring->front().column(), z));
      ask(nodes);
    }
    for (;;) {
      std::vector<std::size_t> nodes;
      for (ColumnRun& run : *ring) {
        if (run.done()) continue;
        run.advance(known_);
        for (int z : run.pending()) nodes.push_back(known_.node(run.column(), z));
      }
      if (nodes.empty()) break;
      ask(nodes);
    }
    for (const ColumnRun& run : *ring) {
      const auto c = static_cast<std::size_t>(run.column());
      state_[c] = run.empty() ? State::kEmpty : State::kRun;
      if (!run.empty()) lo_[c] = run.lo(), hi_[c] = run.hi();
    }
  }

  void ask(const std::vector<std::size_t>& nodes) {
    const std::vector<std::uint8_t> f = feasible_(nodes);
    for (std::size_t k = 0; k < nodes.size(); ++k) known_.set(nodes[k], f[k]);
    probes_ += nodes.size();
  }

  const GridSpec& grid_;
  const FeasibilityOracle& feasible_;
  KnownNodes known_;
  int nx_, ny_, nz_;
  std::vector<State> state_;
  std::vector<int> lo_, hi_;
  std::size_t probes_ = 0;
};

}  // namespace

ColumnSearchResult column_search(const GridSpec& grid, int seed_i, int seed_j, const FeasibilityOracle& feasible) {
  if (seed_i < 0 || seed_i >= grid.n[0] || seed_j < 0 || seed_j >= grid.n[1]) {
    throw std::invalid_argument("column_search: the seed column is outside the grid");
  }
  return RingSearch(grid, feasible).run(seed_i, seed_j);
}

}  // namespace cdpr::core
