#include "core/workspace/largest_box.hpp"

#include <fmt/format.h>

#include <cmath>
#include <stdexcept>

namespace cdpr::core {

namespace {

// A candidate box and its ranking keys (larger volume, then nearer the axis, then more even).
struct Candidate {
  GridBox box;
  long long volume = -1;  ///< product of the interval counts: exact
  double off_axis = 0.0, unevenness = 0.0;
};

constexpr double kTieTolerance = 1e-9;  // m

// The corners in (z, y, x) order: the last key, so that the choice never depends on the
// order the search meets the boxes in.
std::array<int, 6> corner_order(const GridBox& b) { return {b.lo[2], b.lo[1], b.lo[0], b.hi[2], b.hi[1], b.hi[0]}; }

bool better(const Candidate& a, const Candidate& b) {
  if (a.volume != b.volume) return a.volume > b.volume;
  if (std::abs(a.off_axis - b.off_axis) > kTieTolerance) return a.off_axis < b.off_axis;
  if (std::abs(a.unevenness - b.unevenness) > kTieTolerance) return a.unevenness < b.unevenness;
  return corner_order(a.box) < corner_order(b.box);
}

// The 2-D search of one pair of layers.
class LayerSearch {
 public:
  LayerSearch(const GridSpec& grid, const BoxSearch& search) : grid_(grid), search_(search) {
    nx_ = grid.n[0];
    ny_ = grid.n[1];
    heights_.resize(static_cast<std::size_t>(nx_));
    centre2_x_ = static_cast<int>(std::lround(2.0 * (search.axis.x() - grid.origin.x()) / grid.spacing.x()));
    centre2_y_ = static_cast<int>(std::lround(2.0 * (search.axis.y() - grid.origin.y()) / grid.spacing.y()));
  }

  // Offers every candidate rectangle of `layer` between z0 and z1 to `best`.
  void search(const std::vector<std::uint8_t>& layer, int z0, int z1, Candidate* best) {
    if (search_.shape == BoxShape::kFree) {
      free_rectangles(layer, z0, z1, best);
    } else {
      centred_rectangles(layer, z0, z1, best);
    }
  }

 private:
  void offer(int x0, int x1, int y0, int y1, int z0, int z1, Candidate* best) const {
    Candidate c;
    c.box = GridBox{{x0, y0, z0}, {x1, y1, z1}};
    c.volume = static_cast<long long>(x1 - x0) * (y1 - y0) * (z1 - z0);
    const double cx = grid_.origin.x() + 0.5 * (x0 + x1) * grid_.spacing.x();
    const double cy = grid_.origin.y() + 0.5 * (y0 + y1) * grid_.spacing.y();
    c.off_axis = std::hypot(cx - search_.axis.x(), cy - search_.axis.y());
    c.unevenness = std::abs((x1 - x0) * grid_.spacing.x() - (y1 - y0) * grid_.spacing.y());
    if (better(c, *best)) *best = c;
  }

  // Every maximal all-true rectangle, by the histogram-and-stack method.
  void free_rectangles(const std::vector<std::uint8_t>& layer, int z0, int z1, Candidate* best) {
    std::fill(heights_.begin(), heights_.end(), 0);
    for (int y = 0; y < ny_; ++y) {
      for (int x = 0; x < nx_; ++x) heights_[x] = layer[static_cast<std::size_t>(x + nx_ * y)] ? heights_[x] + 1 : 0;
      stack_.clear();
      for (int x = 0; x <= nx_; ++x) {
        const int h = x < nx_ ? heights_[x] : 0;
        while (!stack_.empty() && heights_[stack_.back()] >= h) {
          const int height = heights_[stack_.back()];
          stack_.pop_back();
          const int left = stack_.empty() ? 0 : stack_.back() + 1;
          if (height > 0) offer(left, x - 1, y - height + 1, y, z0, z1, best);
        }
        stack_.push_back(x);
      }
    }
  }

  // Rectangles whose centre is the axis: x0 + x1 = centre2_x, y0 + y1 = centre2_y.
  void centred_rectangles(const std::vector<std::uint8_t>& layer, int z0, int z1, Candidate* best) const {
    if (centre2_x_ < 0 || centre2_x_ > 2 * (nx_ - 1) || centre2_y_ < 0 || centre2_y_ > 2 * (ny_ - 1)) return;
    int y_lo = 0;  // the lowest y0 that every column of the x range allows
    for (int x0 = centre2_x_ / 2; x0 >= 0 && centre2_x_ - x0 < nx_; --x0) {
      const int x1 = centre2_x_ - x0;
      y_lo = std::max({y_lo, column_floor(layer, x0), column_floor(layer, x1)});
      if (2 * y_lo > centre2_y_) return;  // the centre row itself is infeasible
      int y0 = y_lo;
      if (search_.shape == BoxShape::kCentredSquare) {
        y0 = std::max(y0, square_floor(x1 - x0));
        // The feasible y side fell short of the x side: wider x ranges only make it worse.
        if ((centre2_y_ - 2 * y0) * grid_.spacing.y() < (x1 - x0) * grid_.spacing.x() - square_slack()) return;
      }
      if (x1 > x0 && centre2_y_ - y0 > y0) offer(x0, x1, y0, centre2_y_ - y0, z0, z1, best);
    }
  }

  // The smallest y0 with every node of rows y0 .. centre2_y - y0 of column x feasible;
  // beyond the centre (no row) when the centre row is not.
  int column_floor(const std::vector<std::uint8_t>& layer, int x) const {
    int y0 = centre2_y_ / 2;
    if (!layer[static_cast<std::size_t>(x + nx_ * y0)] || !layer[static_cast<std::size_t>(x + nx_ * (centre2_y_ - y0))]) {
      return centre2_y_ / 2 + 1;
    }
    while (y0 > 0 && centre2_y_ - (y0 - 1) < ny_ && layer[static_cast<std::size_t>(x + nx_ * (y0 - 1))] &&
           layer[static_cast<std::size_t>(x + nx_ * (centre2_y_ - y0 + 1))]) {
      --y0;
    }
    return y0;
  }

  // How far the two sides of a square may differ: one grid spacing.
  double square_slack() const { return std::max(grid_.spacing.x(), grid_.spacing.y()) + kTieTolerance; }

  // The y0 that makes the y side at most the slack longer than an x side of `x_intervals`.
  int square_floor(int x_intervals) const {
    const double longest = x_intervals * grid_.spacing.x() + square_slack();
    const int y_intervals = static_cast<int>(std::floor(longest / grid_.spacing.y()));
    const int y0 = (centre2_y_ - y_intervals + 1) / 2;  // y1 - y0 = centre2_y - 2 y0 <= y_intervals
    return std::max(y0, 0);
  }

  const GridSpec& grid_;
  const BoxSearch& search_;
  int nx_ = 0, ny_ = 0, centre2_x_ = 0, centre2_y_ = 0;
  std::vector<int> heights_, stack_;
};

}  // namespace

std::optional<GridBox> largest_box(const GridSpec& grid, const std::vector<std::uint8_t>& mask, const BoxSearch& search) {
  if (mask.size() != grid.size()) {
    throw std::invalid_argument(fmt::format("feasibility mask has {} entries for a grid of {}", mask.size(), grid.size()));
  }
  const int nx = grid.n[0], ny = grid.n[1], nz = grid.n[2];
  const std::size_t layer_size = static_cast<std::size_t>(nx) * static_cast<std::size_t>(ny);
  Candidate best;
  LayerSearch layers(grid, search);
  std::vector<std::uint8_t> layer(layer_size);
  for (int z0 = 0; z0 < nz; ++z0) {
    std::copy(mask.begin() + static_cast<std::ptrdiff_t>(z0 * layer_size),
              mask.begin() + static_cast<std::ptrdiff_t>((z0 + 1) * layer_size), layer.begin());
    for (int z1 = z0; z1 < nz; ++z1) {
      bool any = false;
      const std::size_t offset = static_cast<std::size_t>(z1) * layer_size;
      for (std::size_t i = 0; i < layer_size; ++i) {
        layer[i] = layer[i] && mask[offset + i];
        any = any || layer[i];
      }
      if (!any) break;
      // Even the whole layer could not reach the best box: skip the rectangle search.
      if (static_cast<long long>(z1 - z0) * (nx - 1) * (ny - 1) < best.volume) continue;
      layers.search(layer, z0, z1, &best);
    }
  }
  if (best.volume <= 0) return std::nullopt;
  return best.box;
}

AxisBox to_axis_box(const GridSpec& grid, const GridBox& box) {
  return {grid.node(box.lo[0], box.lo[1], box.lo[2]), grid.node(box.hi[0], box.hi[1], box.hi[2])};
}

}  // namespace cdpr::core
