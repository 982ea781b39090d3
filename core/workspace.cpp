#include "core/workspace.hpp"

#include <fmt/format.h>

#include <cmath>
#include <stdexcept>

namespace cdpr::core {

std::size_t GridSpec::size() const {
  return static_cast<std::size_t>(n[0]) * static_cast<std::size_t>(n[1]) *
         static_cast<std::size_t>(n[2]);
}

std::size_t GridSpec::index(int i, int j, int k) const {
  return static_cast<std::size_t>(i) +
         static_cast<std::size_t>(n[0]) *
             (static_cast<std::size_t>(j) + static_cast<std::size_t>(n[1]) * static_cast<std::size_t>(k));
}

Vec3 GridSpec::node(int i, int j, int k) const {
  return origin + Vec3(i * spacing.x(), j * spacing.y(), k * spacing.z());
}

Vec3 GridSpec::node(std::size_t index) const {
  const int i = static_cast<int>(index % static_cast<std::size_t>(n[0]));
  const std::size_t rest = index / static_cast<std::size_t>(n[0]);
  const int j = static_cast<int>(rest % static_cast<std::size_t>(n[1]));
  const int k = static_cast<int>(rest / static_cast<std::size_t>(n[1]));
  return node(i, j, k);
}

std::vector<Vec3> GridSpec::nodes() const {
  std::vector<Vec3> out;
  out.reserve(size());
  for (std::size_t i = 0; i < size(); ++i) out.push_back(node(i));
  return out;
}

GridSpec grid_over_box(const Vec3& lo, const Vec3& hi, double max_spacing) {
  if (!(max_spacing > 0.0) || !std::isfinite(max_spacing)) {
    throw std::invalid_argument(fmt::format("grid spacing = {} m must be > 0", max_spacing));
  }
  GridSpec grid;
  grid.origin = lo;
  for (int k = 0; k < 3; ++k) {
    const double extent = hi[k] - lo[k];
    if (!(extent >= 0.0) || !std::isfinite(extent)) {
      throw std::invalid_argument(
          fmt::format("grid box is empty on axis {}: [{}, {}] m", "xyz"[k], lo[k], hi[k]));
    }
    // Round down before ceil so that 5 / 0.05 gives 100 intervals, not 101.
    const int intervals = extent == 0.0 ? 0 : static_cast<int>(std::ceil(extent / max_spacing - 1e-9));
    grid.n[k] = intervals + 1;
    grid.spacing[k] = intervals == 0 ? 0.0 : extent / intervals;
  }
  return grid;
}

bool AxisBox::contains(const Vec3& p, double tolerance) const {
  for (int k = 0; k < 3; ++k) {
    if (p[k] < min[k] - tolerance || p[k] > max[k] + tolerance) return false;
  }
  return true;
}

AxisBox intersect(const AxisBox& a, const AxisBox& b) {
  AxisBox out{a.min.cwiseMax(b.min), a.max.cwiseMin(b.max)};
  out.max = out.max.cwiseMax(out.min);
  return out;
}

namespace {

struct Rectangle {
  double area = -1.0;
  int x0 = 0, x1 = 0, y0 = 0, y1 = 0;
};

// Largest (x1 - x0) dx * (y1 - y0) dy over the all-true rectangles of a 2-D mask, by the
// histogram-and-stack method: every maximal rectangle is met once, and the measure grows
// with both sides, so its maximum is among them.
Rectangle largest_rectangle(const std::vector<std::uint8_t>& layer, int nx, int ny, double dx,
                            double dy) {
  Rectangle best;
  std::vector<int> heights(static_cast<std::size_t>(nx), 0);
  std::vector<int> stack;
  stack.reserve(static_cast<std::size_t>(nx) + 1);
  for (int y = 0; y < ny; ++y) {
    for (int x = 0; x < nx; ++x) {
      heights[x] = layer[static_cast<std::size_t>(x + nx * y)] ? heights[x] + 1 : 0;
    }
    stack.clear();
    for (int x = 0; x <= nx; ++x) {
      const int h = x < nx ? heights[x] : 0;
      while (!stack.empty() && heights[stack.back()] >= h) {
        const int top = stack.back();
        stack.pop_back();
        const int height = heights[top];
        const int left = stack.empty() ? 0 : stack.back() + 1;
        const int right = x - 1;
        const double area = (right - left) * dx * (height - 1) * dy;
        if (height > 0 && area > best.area) best = {area, left, right, y - height + 1, y};
      }
      stack.push_back(x);
    }
  }
  return best;
}

}  // namespace

std::optional<GridBox> largest_box(const GridSpec& grid, const std::vector<std::uint8_t>& mask) {
  if (mask.size() != grid.size()) {
    throw std::invalid_argument(
        fmt::format("feasibility mask has {} entries for a grid of {}", mask.size(), grid.size()));
  }
  const int nx = grid.n[0], ny = grid.n[1], nz = grid.n[2];
  const std::size_t layer_size = static_cast<std::size_t>(nx) * static_cast<std::size_t>(ny);
  std::optional<GridBox> best;
  double best_volume = 0.0;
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
      const double depth = (z1 - z0) * grid.spacing.z();
      // Even the whole layer could not beat the best box: skip the rectangle search.
      if (depth * (nx - 1) * grid.spacing.x() * (ny - 1) * grid.spacing.y() <= best_volume) continue;
      const Rectangle r = largest_rectangle(layer, nx, ny, grid.spacing.x(), grid.spacing.y());
      const double volume = r.area * depth;
      if (r.area >= 0.0 && volume > best_volume) {
        best_volume = volume;
        best = GridBox{{r.x0, r.y0, z0}, {r.x1, r.y1, z1}};
      }
    }
  }
  return best;
}

AxisBox to_axis_box(const GridSpec& grid, const GridBox& box) {
  return {grid.node(box.lo[0], box.lo[1], box.lo[2]), grid.node(box.hi[0], box.hi[1], box.hi[2])};
}

}  // namespace cdpr::core
