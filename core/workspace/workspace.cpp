#include "core/workspace/workspace.hpp"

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

}  // namespace cdpr::core
