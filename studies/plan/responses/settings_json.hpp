#pragma once
// The JSON of the values a response's settings are made of, every field: the responses'
// stage-cache key is their serialisation (plan_responses.hpp, responses_key), so a field
// left out would let --resume reuse results measured with other settings.

#include <nlohmann/json.hpp>
#include <vector>

#include "core/workspace/workspace.hpp"
#include "studies/index/index_settings.hpp"
#include "studies/workspace/workspace_study.hpp"

namespace cdpr::studies {

/// [x, y, z], each exact (JSON numbers round-trip).
nlohmann::json json_of(const core::Vec3& point);
/// [[x, y, z], ...].
nlohmann::json json_of(const std::vector<core::Vec3>& points);
/// {"min": [x, y, z], "max": [x, y, z]}.
nlohmann::json json_of(const core::AxisBox& box);
/// {"rule", "points", "cells", "samples"}: every field, whichever the rule uses.
nlohmann::json json_of(const IndexSettings& index);
/// {"spacing", "shape"}: an RW_max search.
nlohmann::json json_of(const WorkspaceSettings& rw_max);

}  // namespace cdpr::studies
