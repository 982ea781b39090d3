#pragma once
// The feasible workspace on a grid (MODEL.md §6) and RW_max, the largest feasible box with
// faces parallel to the frame.

#include <optional>
#include <string>

#include "core/largest_box.hpp"
#include "core/workspace.hpp"
#include "studies/evaluation/status_counts.hpp"
#include "studies/study_context.hpp"

namespace cdpr::studies {

struct WorkspaceSettings {
  double spacing = 0.05;  ///< m, node spacing at most
  core::BoxShape shape = core::BoxShape::kFree;  ///< of RW_max, centred on the frame's centre
};

struct Workspace {
  core::GridSpec grid;
  StatusCounts counts;  ///< grid nodes by status
  std::optional<core::AxisBox> rw_max;
};

/// The grid over the frame's bounding box (floor to the lowest pulley).
core::GridSpec frame_grid(const core::Robot& robot, double spacing);

/// @throws std::invalid_argument for spacing <= 0 or a grid beyond the memory budget.
void validate(const StudyContext& ctx, const WorkspaceSettings& settings);

/// Evaluates the frame grid and finds RW_max (a stage named `name`: checkpointed, cached).
Workspace compute_workspace(const StudyContext& ctx, const WorkspaceSettings& settings,
                            const std::string& name = "workspace");

/// Stage-cache codec (defined with the writer).
std::string encode(const Workspace& workspace);
void decode(const std::string& text, Workspace* workspace);

}  // namespace cdpr::studies
