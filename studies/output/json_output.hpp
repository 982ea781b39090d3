#pragma once
// JSON at the edges: the pieces every summary.json and stage-cache codec shares.

#include <nlohmann/json.hpp>
#include <optional>
#include <string>

#include "core/workspace/workspace.hpp"
#include "studies/evaluation/orientation_errors.hpp"
#include "studies/evaluation/status_counts.hpp"

namespace cdpr::studies {

/// Writes `json` (pretty) to `path`. @throws std::runtime_error when it cannot.
void write_json(const std::string& path, const nlohmann::json& json);

/// `summary` with the build that computed it under "cdpr" (engine::version_json: version, git
/// commit, compiler, build type), as every summary.json has it.
nlohmann::json with_build(nlohmann::json summary);
/// Writes with_build(summary) to DIR/summary.json.
void write_summary_json(const std::string& dir, nlohmann::json summary);

/// The key of the feasible points whose set pushes, inside "statuses" (part of "converged").
inline constexpr const char* kPushingKey = "converged_pushing";

/// {"converged": n, "over_tension": n, ..., "converged_pushing": n} for every non-zero
/// count.
nlohmann::json status_counts_json(const StatusCounts& counts);

/// {"min": [...], "max": [...], "volume": v}, or null.
nlohmann::json box_json(const std::optional<core::AxisBox>& box);

/// [x, y, z].
nlohmann::json vec3_json(const core::Vec3& v);

/// The number, or null when it is not finite (NaN: nothing feasible).
nlohmann::json number_or_null(double value);

/// The number, or null when it is absent (a study's optional aggregate).
nlohmann::json optional_json(const std::optional<double>& value);
/// {"min", "max", "mean"} (rad), written only for a rigid platform: `summary` is left as it
/// is without one, so a point mass's summaries keep their keys.
void add_orientation_errors(const std::optional<OrientationErrors>& errors, nlohmann::json* summary);

}  // namespace cdpr::studies
