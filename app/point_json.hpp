#pragma once
// JSON form of point results (the `cdpr point --json` schema).

#include <nlohmann/json.hpp>

#include "core/point_evaluation.hpp"

namespace cdpr::app {

nlohmann::json to_json(const core::Vec3& v);
/// 1-based cable numbers.
nlohmann::json set_to_json(const core::CableSet& set);
nlohmann::json to_json(const core::SetResult& result);
/// p_des, feasible, p, error, set, tensions (null when no set is feasible), candidates.
nlohmann::json to_json(const core::PointResult& point);

}  // namespace cdpr::app
