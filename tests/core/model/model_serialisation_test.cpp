// The canonical model text behind every checkpoint and stage key: each field of the robot
// and of the options moves it, the robot part reads back as the same robot, and the enum
// tables and field counts it relies on are what they claim.
#include <catch2/catch.hpp>

#include <functional>
#include <nlohmann/json.hpp>

#include "core/support/enum_names.hpp"
#include "core/support/field_count.hpp"
#include "core/model/model_serialisation.hpp"
#include "core/robot/robot_file.hpp"

namespace core = cdpr::core;

namespace {

using RobotEdit = std::function<void(core::Robot*)>;
using OptionsEdit = std::function<void(core::EvaluationOptions*)>;

// One edit per field (a struct field counts once, its own fields are edited below).
const std::vector<RobotEdit>& robot_edits() {
  static const std::vector<RobotEdit> edits = {
      [](core::Robot* r) { r->name = "other"; },
      [](core::Robot* r) { r->pulleys[1].x() += 1e-9; r->winches[1].x() += 1e-9; },
      [](core::Robot* r) { r->winches[2].z() = 0.25; },
      [](core::Robot* r) { r->platform_mass = 301.0; },
      [](core::Robot* r) { r->gravity = 9.80; },
      [](core::Robot* r) { r->cable.young_modulus *= 1.0 + 1e-12; },
      [](core::Robot* r) { r->cable_young_modulus.assign(4, r->cable.young_modulus); },
      [](core::Robot* r) { r->pulley.lever_arm = 0.12; },
      [](core::Robot* r) { r->floor = 0.0; },
      [](core::Robot* r) { r->cable_pulleys.assign(4, r->pulley); },
      [](core::Robot* r) { r->anchors.assign(4, core::Vec3::Zero()); },
      [](core::Robot* r) { r->center_of_mass.z() = 0.1; r->anchors.assign(4, core::Vec3::Zero()); },
      [](core::Robot* r) { r->cable_length_offset = {0.0, 1e-3, 0.0, 0.0}; },
      [](core::Robot* r) { r->pulley_axes.assign(4, core::Vec3::UnitZ()); r->pulley_axes[0] = core::Vec3(0.6, 0.0, 0.8); },
      [](core::Robot* r) { r->ceiling = 4.5; },
      [](core::Robot* r) { r->sources = {{"pulleys", "a test"}}; }};
  return edits;
}
const std::vector<RobotEdit>& part_edits() {
  static const std::vector<RobotEdit> edits = {
      [](core::Robot* r) { r->cable.diameter = 0.005; },      [](core::Robot* r) { r->cable.max_tension = 5000; },
      [](core::Robot* r) { r->cable.linear_mass = 0.0625; },   [](core::Robot* r) { r->cable.law_e2 = 1e12; },
      [](core::Robot* r) { r->cable.law_e3 = 1e13; },       [](core::Robot* r) { r->cable.min_tension = 5.0; },
      [](core::Robot* r) { r->pulley.joint = core::Joint::kDR; }, [](core::Robot* r) { r->pulley.radius = 0.05; }};
  return edits;
}
const std::vector<OptionsEdit>& option_edits() {
  static const std::vector<OptionsEdit> edits = {
      [](core::EvaluationOptions* o) { o->model.exact_dr = true; },
      [](core::EvaluationOptions* o) { o->model.strict = true; },
      [](core::EvaluationOptions* o) { o->model.elastic = false; },
      [](core::EvaluationOptions* o) { o->model.tension_check = core::TensionCheck::kDesiredPose; },
      [](core::EvaluationOptions* o) { o->model.cables = core::CableModel::kAll; },
      [](core::EvaluationOptions* o) { o->model.min_tension = 10.0; },
      [](core::EvaluationOptions* o) { o->model.orientation.y() = 1e-3; },
      [](core::EvaluationOptions* o) { o->model.cable_shape = core::CableShape::kCatenary; },
      [](core::EvaluationOptions* o) { o->model.controller = core::Controller::kPretensioned; },
      [](core::EvaluationOptions* o) { o->solver.kind = core::SolverKind::kPaper; },
      [](core::EvaluationOptions* o) { o->solver.residual_tolerance = 1e-10; },
      [](core::EvaluationOptions* o) { o->solver.max_iterations = 51; },
      [](core::EvaluationOptions* o) { o->solver.epsilon_p = 2e-5; },
      [](core::EvaluationOptions* o) { o->solver.max_paper_iterations = 2001; }};
  return edits;
}

}  // namespace

TEST_CASE("canonical model: every field of the robot and the options moves it", "[model_serialisation]") {
  // A field added to these structs needs an edit here too: the counts below fail first.
  CHECK(robot_edits().size() == core::field_count<core::Robot>());
  CHECK(part_edits().size() + 2 == core::field_count<core::CableSpec>() + core::field_count<core::PulleyDesign>());
  CHECK(option_edits().size() == core::field_count<core::ModelOptions>() + core::field_count<core::SolverOptions>());
  const core::Robot robot = core::preset_robot("cdpr4");
  const std::string base = core::canonical_model(robot, {});
  std::vector<RobotEdit> all = robot_edits();
  all.insert(all.end(), part_edits().begin(), part_edits().end());
  for (std::size_t e = 0; e < all.size(); ++e) {
    INFO("robot edit " << e);
    core::Robot edited = robot;
    all[e](&edited);
    CHECK(core::canonical_model(edited, {}) != base);
  }
  for (std::size_t e = 0; e < option_edits().size(); ++e) {
    INFO("options edit " << e);
    core::EvaluationOptions edited;
    option_edits()[e](&edited);
    CHECK(core::canonical_model(robot, edited) != base);
  }
}

TEST_CASE("canonical model: its robot reads back as the same robot", "[model_serialisation]") {
  core::Robot robot = core::preset_robot("cdpr3");
  robot.cable_young_modulus = {90e9, 100e9, 110e9};
  robot.cable_length_offset = {0.004, -0.002, 1e-17};
  robot.floor = 0.0;
  robot.winches[0].z() = 0.5;
  const nlohmann::json doc = nlohmann::json::parse(core::canonical_model(robot, {}));
  const core::Robot again = core::parse_robot_json(doc["robot"].dump(), "canonical");
  CHECK(core::canonical_model(again, {}) == core::canonical_model(robot, {}));
}

namespace {
enum class Three { kA, kB, kC };
}  // namespace

TEST_CASE("enum tables: complete only when they name every enumerator in order", "[enum_names]") {
  static_assert(core::enum_count<Three>() == 3);
  constexpr auto full = core::enum_names(std::pair{Three::kA, "a"}, std::pair{Three::kB, "b"}, std::pair{Three::kC, "c"});
  constexpr auto missing = core::enum_names(std::pair{Three::kA, "a"}, std::pair{Three::kB, "b"});
  constexpr auto swapped = core::enum_names(std::pair{Three::kB, "b"}, std::pair{Three::kA, "a"}, std::pair{Three::kC, "c"});
  static_assert(full.complete() && !missing.complete() && !swapped.complete());
  CHECK(std::string(full.name(Three::kB)) == "b");
  CHECK(core::parse_enum(full, "c", "letter") == Three::kC);
  CHECK_THROWS_WITH(core::parse_enum(full, "d", "letter"), "letter \"d\" is not one of a, b, c");
  CHECK(full.names() == std::vector<std::string>{"a", "b", "c"});
  CHECK(core::enum_count<core::Joint>() == core::kJoints.size());
}
