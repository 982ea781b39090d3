#pragma once
// What the workspace study writes: summary.json with RW_max and the feasible fraction.

#include <nlohmann/json.hpp>

#include "studies/workspace/workspace_study.hpp"

namespace cdpr::studies {

nlohmann::json workspace_summary_json(const std::string& configuration, const Workspace& workspace);

/// Writes `summary` as summary.json into ctx.out_dir; logs RW_max.
void write_workspace(const StudyContext& ctx, const Workspace& workspace, const nlohmann::json& summary);

}  // namespace cdpr::studies
