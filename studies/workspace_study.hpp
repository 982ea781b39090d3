#pragma once
// The feasible workspace on a grid (MODEL.md §6) and RW_max, the largest feasible box with
// faces parallel to the frame.

#include <nlohmann/json.hpp>
#include <optional>

#include "core/workspace.hpp"
#include "studies/study_context.hpp"

namespace cdpr::studies {

struct WorkspaceSettings {
  double spacing = 0.05;  ///< m, node spacing at most
};

struct Workspace {
  core::GridSpec grid;
  StatusCounts counts;  ///< grid nodes by status
  std::optional<core::AxisBox> rw_max;
};

/// The grid over the frame's bounding box (floor to the lowest pulley).
core::GridSpec frame_grid(const core::Robot& robot, double spacing);

/// Evaluates the frame grid and finds RW_max (a stage named `name`: checkpointed, cached).
Workspace compute_workspace(const StudyContext& ctx, const WorkspaceSettings& settings,
                            const std::string& name = "workspace");

/// {"min": [...], "max": [...], "volume": v}, or null; and back.
nlohmann::json box_json(const std::optional<core::AxisBox>& box);
std::optional<core::AxisBox> box_from_json(const nlohmann::json& json);

/// Runs the study in ctx.out_dir: summary.json with rw_max and the feasible volume.
nlohmann::json run_workspace_study(const StudyContext& ctx, const WorkspaceSettings& settings);

}  // namespace cdpr::studies
