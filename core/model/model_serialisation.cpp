#include "core/model/model_serialisation.hpp"

#include <nlohmann/json.hpp>

#include "core/support/field_count.hpp"
#include "core/robot/robot_file.hpp"

namespace cdpr::core {

namespace {

using nlohmann::json;

// A field added to one of these structs must be added below, and to the count.
static_assert(field_count<ModelOptions>() == 9, "serialise every ModelOptions field in model_json");
static_assert(field_count<SolverOptions>() == 5, "serialise every SolverOptions field in solver_json");
static_assert(field_count<EvaluationOptions>() == 2, "serialise every EvaluationOptions field in options_to_json");

json model_json(const ModelOptions& m) {
  json out = {{"exact_dr", m.exact_dr},
          {"strict", m.strict},
          {"elastic", m.elastic},
          {"tension_check", to_string(m.tension_check)},
          {"cables", to_string(m.cables)},
          {"min_tension", m.min_tension},
          {"orientation", {m.orientation.x(), m.orientation.y(), m.orientation.z()}}};
  // Written only when it is not the default, so that straight-cable fingerprints (checkpoints)
  // stay those of before the catenary existed.
  if (m.cable_shape != CableShape::kStraight) out["cable"] = to_string(m.cable_shape);
  if (m.controller != Controller::kStandard) out["controller"] = to_string(m.controller);  // likewise
  return out;
}

json solver_json(const SolverOptions& s) {
  return {{"kind", to_string(s.kind)},
          {"residual_tolerance", s.residual_tolerance},
          {"max_iterations", s.max_iterations},
          {"epsilon_p", s.epsilon_p},
          {"max_paper_iterations", s.max_paper_iterations}};
}

}  // namespace

std::string options_to_json(const EvaluationOptions& options) {
  return json{{"model", model_json(options.model)}, {"solver", solver_json(options.solver)}}.dump();
}

std::string canonical_model(const Robot& robot, const EvaluationOptions& options) {
  return json{{"robot", json::parse(robot_to_json(robot))}, {"options", json::parse(options_to_json(options))}}.dump();
}

}  // namespace cdpr::core
