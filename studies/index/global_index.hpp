#pragma once
// The global index (paper eq. 15): the mean pose error over a box (RW_C), by the rule the
// settings name, with its estimated error and what it cost.

#include <limits>
#include <string>
#include <vector>

#include "core/workspace/workspace.hpp"
#include "studies/evaluation/status_counts.hpp"
#include "studies/index/index_settings.hpp"
#include "studies/study_context.hpp"

namespace cdpr::studies {

/// The index of one robot over a box.
struct GlobalIndex {
  IndexRule rule = IndexRule::kGrid;
  double index = 0.0;  ///< m, NaN when no point is feasible
  /// A rigid platform's mean orientation error over the same points, rad; NaN for a point
  /// mass or when no point is feasible.
  double orientation_index = std::numeric_limits<double>::quiet_NaN();
  /// rad, the rule's estimate of orientation_index's error, as `error` is index's.
  double orientation_index_error = std::numeric_limits<double>::quiet_NaN();
  /// m: grid, |equal-weight mean - trapezoid-weighted mean| of the same nodes, how far the
  /// paper's mean is from the integral; surrogate, |index - the same rule with K/2 cells|.
  double error = 0.0;
  std::size_t solves = 0;      ///< desired poses evaluated (nodes inside the frame)
  std::size_t set_solves = 0;  ///< DEGM_E solves, one per (pose, cable set)
  std::size_t feasible = 0;    ///< nodes with a feasible set (the grid averages these)
  double feasible_fraction = 0.0;  ///< of the box: grid, of the nodes; surrogate, of its volume
  StatusCounts counts;         ///< every node, by status (excluded ones say why)
  std::vector<std::size_t> infeasible;  ///< indices of the nodes left out
};

/// The regular grid of about `points` nodes (ceil(N^(1/3)) on every axis) spanning `box`.
/// @throws std::invalid_argument when points < 8 (2 per axis).
core::GridSpec index_grid(const core::AxisBox& box, std::size_t points);

/// The global index of ctx.robot over `box` by `settings`: a stage named `name`
/// (checkpointed, cached). @throws std::invalid_argument for invalid settings.
GlobalIndex global_index(const StudyContext& ctx, const core::AxisBox& box, const IndexSettings& settings,
                         const std::string& name);

/// The rules (grid_index.cpp, surrogate_index.cpp), without the stage.
GlobalIndex grid_index(const StudyContext& ctx, const core::AxisBox& box, std::size_t points,
                       const std::string& name);
GlobalIndex surrogate_index(const StudyContext& ctx, const core::AxisBox& box, const IndexSettings& settings,
                            const std::string& name);
/// The surrogate rule where the equilibrium holds every cable (a rigid platform, or
/// --cables all): a rank-1 lattice rule on the graded box (every_cable_index.cpp).
GlobalIndex every_cable_surrogate_index(const StudyContext& ctx, const core::AxisBox& box,
                                        const IndexSettings& settings, const std::string& name);

}  // namespace cdpr::studies
