// RW_max: the largest feasible box of each shape, with the tie-break rule, against a brute
// force that enumerates every box; a symmetric set gets a symmetric box.
#include <catch2/catch.hpp>

#include <cmath>

#include "core/workspace/largest_box.hpp"
#include "core/robot/random_points.hpp"

using namespace cdpr;
using core::Vec3;

namespace {

struct Brute {
  long long volume = -1;
  double off_axis = 0, uneven = 0;
  core::GridBox box;
};

// Every box of the grid, kept by the documented rule.
std::optional<core::GridBox> brute_force(const core::GridSpec& g, const std::vector<std::uint8_t>& mask,
                                         const core::BoxSearch& search) {
  const int nx = g.n[0], ny = g.n[1], nz = g.n[2];
  const double cx2 = std::lround(2 * (search.axis.x() - g.origin.x()) / g.spacing.x());
  const double cy2 = std::lround(2 * (search.axis.y() - g.origin.y()) / g.spacing.y());
  const double slack = std::max(g.spacing.x(), g.spacing.y()) + 1e-9;
  Brute best;
  for (int z0 = 0; z0 < nz; ++z0) for (int y0 = 0; y0 < ny; ++y0) for (int x0 = 0; x0 < nx; ++x0)
  for (int z1 = z0; z1 < nz; ++z1) for (int y1 = y0; y1 < ny; ++y1) for (int x1 = x0; x1 < nx; ++x1) {
    if (search.shape != core::BoxShape::kFree && (x0 + x1 != cx2 || y0 + y1 != cy2)) continue;
    const double wx = (x1 - x0) * g.spacing.x(), wy = (y1 - y0) * g.spacing.y();
    if (search.shape == core::BoxShape::kCentredSquare && std::abs(wx - wy) > slack) continue;
    bool all = true;
    for (int k = z0; k <= z1 && all; ++k) for (int j = y0; j <= y1 && all; ++j)
      for (int i = x0; i <= x1 && all; ++i) all = mask[g.index(i, j, k)];
    if (!all) continue;
    Brute c;
    c.volume = static_cast<long long>(x1 - x0) * (y1 - y0) * (z1 - z0);
    c.off_axis = std::hypot(g.origin.x() + 0.5 * (x0 + x1) * g.spacing.x() - search.axis.x(),
                            g.origin.y() + 0.5 * (y0 + y1) * g.spacing.y() - search.axis.y());
    c.uneven = std::abs(wx - wy);
    c.box = core::GridBox{{x0, y0, z0}, {x1, y1, z1}};
    // Enumerated with the lower corner in (z, y, x) order, then the upper: the first of a
    // full tie is the documented last key.
    const bool wins = c.volume != best.volume ? c.volume > best.volume
                      : std::abs(c.off_axis - best.off_axis) > 1e-9 ? c.off_axis < best.off_axis
                                                                    : c.uneven < best.uneven - 1e-9;
    if (wins) best = c;
  }
  if (best.volume <= 0) return std::nullopt;
  return best.box;
}

bool same(const std::optional<core::GridBox>& a, const std::optional<core::GridBox>& b) {
  if (!a || !b) return !a && !b;
  return a->lo == b->lo && a->hi == b->hi;
}

}  // namespace

TEST_CASE("RW_max: every shape equals a brute force with the tie-break rule on random sets", "[core][workspace]") {
  core::GridSpec grid;
  grid.n = {7, 6, 4};
  grid.spacing = Vec3(0.5, 0.5, 0.7);
  for (core::BoxShape shape : {core::BoxShape::kFree, core::BoxShape::kCentred, core::BoxShape::kCentredSquare}) {
    for (std::uint64_t seed = 0; seed < 40; ++seed) {
      std::vector<std::uint8_t> mask(grid.size());
      for (std::size_t i = 0; i < mask.size(); ++i) mask[i] = core::keyed_uniform(seed, i, 0) < 0.88;
      // Axes on a node, between nodes, and off centre.
      const Eigen::Vector2d axis(seed % 3 == 0 ? 1.5 : seed % 3 == 1 ? 1.25 : 1.0, seed % 2 ? 1.25 : 1.5);
      const core::BoxSearch search{shape, axis};
      INFO("shape " << core::to_string(shape) << ", seed " << seed);
      CHECK(same(core::largest_box(grid, mask, search), brute_force(grid, mask, search)));
    }
  }
}

TEST_CASE("RW_max: a symmetric feasible set gets the centred, even box among equal ones", "[core][workspace]") {
  // A plus sign over an 11 x 11 grid: its two arms (x long or y long) and the boxes shifted
  // along an arm all have the same volume; the rule keeps a centred one.
  const core::GridSpec grid = core::grid_over_box(Vec3(-2.5, -2.5, 0), Vec3(2.5, 2.5, 1), 0.5);
  std::vector<std::uint8_t> mask(grid.size());
  for (std::size_t i = 0; i < grid.size(); ++i) {
    const Vec3 p = grid.node(i);
    mask[i] = (std::abs(p.x()) <= 2.5 && std::abs(p.y()) <= 1.0) || (std::abs(p.y()) <= 2.5 && std::abs(p.x()) <= 1.0);
  }
  const auto box = core::largest_box(grid, mask, {core::BoxShape::kFree, Eigen::Vector2d::Zero()});
  REQUIRE(box);
  const core::AxisBox b = core::to_axis_box(grid, *box);
  CHECK(std::abs(b.min.x() + b.max.x()) < 1e-12);
  CHECK(std::abs(b.min.y() + b.max.y()) < 1e-12);
  // The centred square is the plus sign's centre.
  const auto square = core::largest_box(grid, mask, {core::BoxShape::kCentredSquare, Eigen::Vector2d::Zero()});
  REQUIRE(square);
  const core::AxisBox s = core::to_axis_box(grid, *square);
  CHECK(s.max.x() - s.min.x() == Approx(2.0));
  CHECK(s.max.y() - s.min.y() == Approx(2.0));
  CHECK(core::parse_box_shape("centred_square") == core::BoxShape::kCentredSquare);
  CHECK_THROWS_WITH(core::parse_box_shape("round"), Catch::Matchers::Contains("is not one of free, centred"));
}
