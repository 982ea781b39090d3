#pragma once
// The feasible nodes of a grid without evaluating all of them, for RW_max (MODEL.md §6).
// Every vertical column of nodes is taken to hold its feasible nodes in one run [lo, hi];
// a column's run is found from its neighbours' by probing a few nodes around their ends,
// column after column outwards from a seed column, so the cost grows with the columns, not
// with the nodes.

#include <cstdint>
#include <functional>
#include <vector>

#include "core/workspace/workspace.hpp"

namespace cdpr::core {

/// Feasibility (1 or 0) of grid nodes, in the order of `nodes`. Called with batches that
/// may be evaluated in parallel; every node is asked for at most once.
using FeasibilityOracle = std::function<std::vector<std::uint8_t>(const std::vector<std::size_t>& nodes)>;

/// Stride of the scan of a column whose neighbours' runs give no feasible node: a run of
/// this many nodes or more is never missed; a shorter run cannot hold a box taller than
/// kColumnScanStride - 1 spacings.
constexpr int kColumnScanStride = 4;

struct ColumnSearchResult {
  std::vector<std::uint8_t> mask;  ///< grid.size(): 1 on the nodes of every column's run
  std::size_t probes = 0;          ///< nodes asked of the oracle
  std::size_t columns = 0;         ///< columns searched (the others hold no run)
  bool seed_found = false;         ///< false: the seed column held no feasible node
};

/// The runs of the columns 4-connected (in top view) to the seed column (i, j) through
/// columns holding a run. Each ring of columns is searched in parallel batches: a column
/// probes the mean of its searched neighbours' ends, then gallops and bisects each end;
/// when none of those probes is feasible, it scans its nodes every kColumnScanStride.
/// Exact when every column's feasible nodes are one run and no run shorter than
/// kColumnScanStride is cut off from the others; the seed column is scanned whole.
ColumnSearchResult column_search(const GridSpec& grid, int seed_i, int seed_j, const FeasibilityOracle& feasible);

}  // namespace cdpr::core
