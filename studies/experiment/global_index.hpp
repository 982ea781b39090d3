#pragma once
// The global index (paper eq. 15): the mean pose error over N points spread homogeneously
// through a box (RW_C), here a regular grid with the same count on every axis.

#include <string>
#include <vector>

#include "core/workspace.hpp"
#include "studies/evaluation/status_counts.hpp"
#include "studies/study_context.hpp"

namespace cdpr::studies {

/// Smallest N of a global index: two nodes per axis.
constexpr std::size_t kMinIndexPoints = 8;

/// The regular grid of about `points` nodes (ceil(N^(1/3)) on every axis) spanning `box`.
/// @throws std::invalid_argument when points < 8 (2 per axis).
core::GridSpec index_grid(const core::AxisBox& box, std::size_t points);

/// Key text of an index grid (box and point count) for the stage cache.
std::string box_key(const core::AxisBox& box, std::size_t points);

/// The index of one robot over a point set: the mean error of the feasible points.
struct GlobalIndex {
  double index = 0.0;          ///< m, NaN when no point is feasible
  std::size_t feasible = 0;    ///< points averaged
  StatusCounts counts;         ///< every point, by status (excluded ones say why)
  std::vector<std::size_t> infeasible;  ///< indices of the points left out
};

/// The global index of ctx.robot over `points`: a stage named `name` (checkpointed, cached);
/// `points_key` names the point set in the cache key.
GlobalIndex global_index(const StudyContext& ctx, const std::vector<core::Vec3>& points,
                         const std::string& name, const std::string& points_key);

/// Stage-cache codec (defined in global_index_codec.cpp).
std::string encode(const GlobalIndex& index);
void decode(const std::string& text, GlobalIndex* index);

}  // namespace cdpr::studies
