#pragma once
// The feasible workspace on a grid (MODEL.md §6) and RW_max, the largest feasible box with
// faces parallel to the frame.

#include <optional>
#include <string>

#include "core/workspace/largest_box.hpp"
#include "core/workspace/workspace.hpp"
#include "studies/evaluation/status_counts.hpp"
#include "studies/study.hpp"
#include "studies/study_context.hpp"
#include "studies/workspace/rw_search.hpp"

namespace cdpr::studies {

struct WorkspaceSettings {
  double spacing = 0.05;  ///< m, node spacing at most
  core::BoxShape shape = core::BoxShape::kFree;  ///< of RW_max, centred on the frame's centre
  RwSearch search = RwSearch::kColumns;          ///< how the feasible nodes are found
};

/// --rw-search bound to `search`.
StudyOption rw_search_option(RwSearch* search);

struct Workspace {
  core::GridSpec grid;
  RwSearch search = RwSearch::kExhaustive;
  StatusCounts counts;             ///< the evaluated nodes by status (columns: the probed ones)
  std::size_t solves = 0;          ///< nodes evaluated inside the frame
  std::size_t feasible_nodes = 0;  ///< of the grid (columns: in the runs found)
  std::optional<core::AxisBox> rw_max;
};

/// The grid over the frame's bounding box (floor to the lowest pulley).
core::GridSpec frame_grid(const core::Robot& robot, double spacing);

/// @throws std::invalid_argument for spacing <= 0 or a grid beyond the memory budget.
void validate(const StudyContext& ctx, const WorkspaceSettings& settings);

/// Finds the feasible nodes of the frame grid by settings.search, then RW_max (a stage named
/// `name`: checkpointed, cached). The column search falls back to every node when the
/// column under the frame's centre holds no feasible node.
Workspace compute_workspace(const StudyContext& ctx, const WorkspaceSettings& settings,
                            const std::string& name = "workspace");

}  // namespace cdpr::studies
