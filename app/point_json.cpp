#include "app/point_json.hpp"

#include "core/model/model_serialisation.hpp"

namespace cdpr::app {

using nlohmann::json;

json to_json(const core::Vec3& v) { return json::array({v.x(), v.y(), v.z()}); }

json set_to_json(const core::CableSet& set) {
  return json::array({set[0] + 1, set[1] + 1, set[2] + 1});
}

json to_json(const core::SetResult& result) {
  return {{"set", set_to_json(result.set)},
          {"status", core::to_string(result.status)},
          {"feasible", result.feasible()},
          {"p", to_json(result.p)},
          {"error", result.error},
          {"tensions", to_json(result.tensions)},
          {"iterations", result.iterations},
          {"residual", result.residual},
          {"pushing", result.pushing()}};
}

json to_json(const core::PointResult& point) {
  json out;
  out["p_des"] = to_json(point.p_des);
  out["feasible"] = point.feasible();
  if (point.feasible()) {
    const core::SetResult& chosen = point.chosen();
    out["p"] = to_json(chosen.p);
    out["error"] = chosen.error;
    out["set"] = set_to_json(chosen.set);
    out["tensions"] = to_json(chosen.tensions);
    out["pushing"] = chosen.pushing();
  } else {
    out["p"] = nullptr;
    out["error"] = nullptr;
    out["set"] = nullptr;
    out["tensions"] = nullptr;
    out["pushing"] = nullptr;
  }
  out["candidates"] = json::array();
  for (const core::SetResult& c : point.candidates) out["candidates"].push_back(to_json(c));
  return out;
}

void add_model_fields(const core::Robot& robot, const core::EvaluationOptions& options, nlohmann::json* doc) {
  (*doc)["robot"] = robot.name;
  (*doc)["joint"] = core::to_string(robot.pulley.joint);
  (*doc)["h"] = robot.pulley.lever_arm;
  (*doc)["r_p"] = robot.pulley.radius;
  (*doc)["young_modulus"] = robot.cable.young_modulus;
  (*doc)["platform_mass"] = robot.platform_mass;
  (*doc)["exact_dr"] = options.model.exact_dr;
  (*doc)["model"] = nlohmann::json::parse(core::canonical_model(robot, options));  // every field, as in the cache keys
}

}  // namespace cdpr::app
