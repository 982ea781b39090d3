#pragma once
// How a global index (paper eq. 15) is computed: the rule and its resolution.

#include <cstddef>
#include <cstdint>
#include <string>

#include "core/support/enum_names.hpp"

#include "core/workspace/workspace.hpp"

namespace cdpr::studies {

enum class IndexRule {
  /// The paper's definition: the mean error over a regular grid of N nodes spanning the
  /// box, every feasible node weighted alike.
  kGrid,
  /// The mean error as an integral over the box: every candidate set's error and tensions
  /// interpolated (piecewise quadratic) from a lattice of (2K+1)^3 nodes, feasibility and the
  /// choice of the set applied to the interpolants, integrated by quasi-random points. Where
  /// the equilibrium holds every cable, a rank-1 lattice rule of (2K+1)^3 - 1 solved points.
  kSurrogate,
};

/// "grid", "surrogate".
inline constexpr auto kIndexRuleNames =
    core::enum_names(std::pair{IndexRule::kGrid, "grid"}, std::pair{IndexRule::kSurrogate, "surrogate"});
static_assert(kIndexRuleNames.complete(), "name every IndexRule in kIndexRuleNames");

inline std::string to_string(IndexRule rule) { return kIndexRuleNames.name(rule); }
/// "grid", "surrogate", or "fast" (the recommended integral rule: surrogate).
/// @throws std::invalid_argument for another name, naming the choices.
IndexRule parse_index_rule(const std::string& text);

struct IndexSettings {
  IndexRule rule = IndexRule::kGrid;
  std::size_t points = 250000;  ///< grid: N, ceil(N^(1/3)) nodes per axis
  int cells = 6;                ///< surrogate: K cells per axis, (2K+1)^3 nodes; even
  int samples = 1024;           ///< surrogate: quasi-random points per cell (not where every cable is held)
};

/// K of the fast rule: 6 (IndexSettings' default, and every study's where a set of cables is
/// chosen); 8 in `cdpr study cogiro` and `cdpr bench index` where the equilibrium holds every
/// cable (a rigid platform, --cables all), whose errors climb in layers where a cable goes
/// slack: the largest rule (17^3 - 1 = 4912 points) within 1/50 of the paper's 63^3-node grid
/// (docs/performance.md). Plan files take 6 unless they give `cells`.
constexpr int kFastIndexCells = 6, kEveryCableFastIndexCells = 8;

/// Smallest N of a grid index: two nodes per axis.
constexpr std::size_t kMinIndexPoints = 8;
/// Largest K of a surrogate index (a (2K+1)^3 lattice).
constexpr int kMaxIndexCells = 64;
/// Largest number of quasi-random points per cell.
constexpr int kMaxIndexSamples = 1 << 20;

/// @throws std::invalid_argument naming the value and its limit: N < 8, K odd, < 2 or
///         > kMaxIndexCells, samples < 1 or > kMaxIndexSamples.
void validate(const IndexSettings& settings);

/// Nodes the rule evaluates (before any is found outside the frame); where every cable is
/// held, one more than the lattice rule's points (every_cable_lattice_points).
double index_nodes(const IndexSettings& settings);

/// Key text of an index (box, rule and resolution) for the stage cache.
std::string index_key(const core::AxisBox& box, const IndexSettings& settings);

/// "grid, N = 250047 (63^3)" or "surrogate, K = 6 (2197 nodes), 1024 points per cell" (the
/// rule for a set of cables; describe(settings, true) where every cable is held).
std::string describe(const IndexSettings& settings);

/// Points of the surrogate rule where the equilibrium holds every cable (a rigid platform,
/// --cables all), a rank-1 lattice as large as the K-cell lattice less one, (2K+1)^3 - 1, so
/// that its even points are a lattice of half the size (studies/index/every_cable_index.cpp).
std::int64_t every_cable_lattice_points(int cells);

/// describe(), or where the equilibrium holds every cable (`every_cable`) the lattice rule's
/// surrogate: "rank-1 lattice, K = 8 (4912 points)".
std::string describe(const IndexSettings& settings, bool every_cable);

/// The points an index evaluates: index_nodes, or the lattice rule's where every cable is held.
long long index_points(const IndexSettings& settings, bool every_cable);

}  // namespace cdpr::studies
