// The column search finds every column's run of feasible nodes from its neighbours' with a
// fraction of the probes, exactly when each column holds one run.
#include <catch2/catch.hpp>

#include <cmath>
#include <set>

#include "core/workspace/column_search.hpp"
#include "core/robot/random_points.hpp"

using namespace cdpr;
using core::Vec3;

namespace {

// A region whose columns each hold one run: inside a disc of the top view, from a wavy floor
// lo(x, y) in [0, 0.3] to a wavy ceiling hi(x, y) in [0.55, 0.95]; phases from the seed.
struct WavyRegion {
  std::uint64_t seed;
  bool operator()(const Vec3& p) const {
    const double a = 6.0 * core::keyed_uniform(seed, 0, 0), b = 6.0 * core::keyed_uniform(seed, 1, 0);
    const double r = std::hypot(p.x() - 0.5, p.y() - 0.5);
    if (r > 0.35 + 0.1 * std::sin(3 * std::atan2(p.y() - 0.5, p.x() - 0.5) + a)) return false;
    const double lo = 0.15 * (1 + std::sin(7 * p.x() + a) * std::cos(5 * p.y() + b));
    const double hi = 0.75 + 0.2 * std::sin(4 * p.x() + b) * std::sin(6 * p.y() + a);
    return p.z() >= lo && p.z() <= hi;
  }
};

// An oracle over a mask that records what it was asked.
struct MaskOracle {
  const core::GridSpec& grid;
  std::vector<std::uint8_t> mask;
  std::vector<int> asked = std::vector<int>(grid.size(), 0);
  std::vector<std::uint8_t> operator()(const std::vector<std::size_t>& nodes) {
    std::vector<std::uint8_t> out;
    for (std::size_t n : nodes) {
      ++asked[n];
      out.push_back(mask[n]);
    }
    return out;
  }
};

std::vector<std::uint8_t> mask_of(const core::GridSpec& grid, const WavyRegion& region) {
  std::vector<std::uint8_t> mask(grid.size());
  for (std::size_t i = 0; i < grid.size(); ++i) mask[i] = region(grid.node(i));
  return mask;
}

}  // namespace

TEST_CASE("Column search: the exact mask of one-run columns, each node asked at most once", "[core][rw_max]") {
  const core::GridSpec grid = core::grid_over_box(Vec3(0, 0, 0), Vec3(1, 1, 1), 0.02);  // 51^3
  for (std::uint64_t seed = 0; seed < 5; ++seed) {
    MaskOracle oracle{grid, mask_of(grid, WavyRegion{seed})};
    const core::ColumnSearchResult found =
        core::column_search(grid, 25, 25, [&](const std::vector<std::size_t>& n) { return oracle(n); });
    INFO("seed " << seed);
    REQUIRE(found.seed_found);
    CHECK(found.mask == oracle.mask);
    CHECK(*std::max_element(oracle.asked.begin(), oracle.asked.end()) == 1);
    std::size_t asked = 0;
    for (int a : oracle.asked) asked += static_cast<std::size_t>(a);
    CHECK(asked == found.probes);
    CHECK(found.probes * 5 < grid.size());  // 51 nodes a column, a handful probed
  }
}

TEST_CASE("Column search: its stated limits (one run a column, connected to the seed)", "[core][rw_max]") {
  const core::GridSpec grid = core::grid_over_box(Vec3(0, 0, 0), Vec3(1, 1, 1), 0.05);  // 21^3
  std::vector<std::uint8_t> mask(grid.size(), 0);
  const auto fill = [&](int i0, int i1, int z0, int z1) {
    for (int i = i0; i <= i1; ++i) for (int j = 5; j <= 15; ++j) for (int z = z0; z <= z1; ++z) mask[grid.index(i, j, z)] = 1;
  };
  fill(5, 12, 0, 15);
  fill(15, 18, 2, 10);  // not 4-connected to the seed's columns
  MaskOracle oracle{grid, mask};
  const auto ask = [&](const std::vector<std::size_t>& n) { return oracle(n); };
  const core::ColumnSearchResult found = core::column_search(grid, 10, 10, ask);
  REQUIRE(found.seed_found);
  for (std::size_t n = 0; n < grid.size(); ++n) {
    const int i = static_cast<int>(n % 21);
    INFO("node " << n);
    CHECK(found.mask[n] == (i <= 12 ? mask[n] : 0));
  }
  CHECK_FALSE(core::column_search(grid, 0, 0, ask).seed_found);
  CHECK_THROWS_WITH(core::column_search(grid, 21, 0, ask), Catch::Matchers::Contains("outside the grid"));
}
