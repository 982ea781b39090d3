#pragma once
// JSON form of point results (the `cdpr point --json` schema).

#include <nlohmann/json.hpp>

#include "core/three_cable/point_evaluation.hpp"

namespace cdpr::app {

nlohmann::json to_json(const core::Vec3& v);
/// 1-based cable numbers.
nlohmann::json set_to_json(const core::CableSet& set);
nlohmann::json to_json(const core::SetResult& result);
/// p_des, feasible, p, error, set, tensions (null when no set is feasible), candidates.
nlohmann::json to_json(const core::PointResult& point);
/// The robot and model of a result, in every model's JSON: robot, joint, h, r_p,
/// young_modulus, platform_mass, exact_dr and the canonical `model` (every field).
void add_model_fields(const core::Robot& robot, const core::EvaluationOptions& options, nlohmann::json* doc);

}  // namespace cdpr::app
