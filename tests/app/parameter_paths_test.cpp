// Every entry of the parameter registry through every interface: the command-line flag, the
// plan factor and the registry itself give the same robot and options, bit for bit (the
// canonical model text of the cache keys). The Python setters are checked against the same
// flags in python/tests.
#include <catch2/catch.hpp>

#include <map>
#include <nlohmann/json.hpp>
#include <sstream>

#include "app/run_cli.hpp"
#include "core/model/model_serialisation.hpp"
#include "core/model/parameters.hpp"
#include "core/robot/robot.hpp"
#include "studies/plan/plan_run.hpp"

namespace {

// A value each entry takes on CDPR4 (Table 1 pulley), different from the preset's; indexed
// entries at cable 2. A new registry entry without a value here fails the first test.
const std::map<std::string, std::string>& sample_values() {
  static const std::map<std::string, std::string> values = {
      {"pulley.joint", "dr"},          {"pulley.lever_arm", "0.125"},   {"pulley.radius", "0.05"},
      {"cable.young_modulus", "9e10"}, {"cable.young_modulus[i]", "8e10"}, {"cable.diameter", "0.005"},
      {"cable.max_tension", "6000"},   {"platform_mass", "250"},        {"gravity", "9.7"},
      {"winches.z", "0.5"},            {"winches[i].z", "0.25"},        {"pulleys[i].x", "2.4"},
      {"pulleys[i].y", "-2.45"},       {"pulleys[i].z", "4.9"},         {"frame.scale", "1.1"},
      {"model.tension_check", "desired"}, {"model.solver", "paper"},    {"model.strict", "on"},
      {"model.exact_dr", "on"},        {"model.rigid", "on"},           {"model.cables", "all"},
      {"pulleys[i].joint", "dr"},      {"pulleys[i].lever_arm", "0.12"}, {"pulleys[i].radius", "0.06"},
      {"platform.mass", "120"},        {"platform.anchors[i].x", "0.2"}, {"platform.anchors[i].y", "-0.2"},
      {"platform.anchors[i].z", "0.1"}, {"platform.center_of_mass.x", "0.05"}, {"platform.center_of_mass.y", "-0.05"},
      {"platform.center_of_mass.z", "0.3"}, {"orientation.roll", "0.05"}, {"orientation.pitch", "-0.04"},
      {"orientation.yaw", "0.1"},      {"model.min_tension", "20"},     {"cables[i].length_offset", "0.004"},
      {"cable.linear_mass", "0.0625"}, {"model.cable", "catenary"},   {"cable.law_e2", "1.5e12"},
      {"cable.law_e3", "1e13"},        {"model.controller", "pretensioned"}};
  return values;
}

// Entries whose sample needs another entry beside it, on every path: the pretensioned
// controller plans every cable, so the point mass takes the every-cable model.
const std::map<std::string, std::pair<std::string, std::string>>& companions() {
  static const std::map<std::string, std::pair<std::string, std::string>> values = {
      {"model.controller", {"model.cables", "all"}}};
  return values;
}

std::string name_of(const cdpr::core::ParameterEntry& e) {
  std::string name = e.pattern;
  const std::size_t at = name.find("[i]");
  if (at != std::string::npos) name.replace(at, 3, "[2]");
  return name;
}

// The model as the registry makes it.
std::string through_registry(const cdpr::core::ParameterEntry& e, const std::string& value) {
  cdpr::core::Robot robot = cdpr::core::preset_robot("cdpr4");
  cdpr::core::EvaluationOptions options;
  const cdpr::core::Parameter parameter(name_of(e), robot.cable_count());
  if (e.categorical()) parameter.apply(value, &robot, &options);
  else parameter.apply(std::stod(value), &robot, &options);
  if (const auto c = companions().find(e.pattern); c != companions().end()) {
    cdpr::core::Parameter(c->second.first, robot.cable_count()).apply(c->second.second, &robot, &options);
  }
  return cdpr::core::canonical_model(robot, options);
}

// The model as a plan factor at this level makes it.
std::string through_plan(const cdpr::core::ParameterEntry& e, const std::string& value) {
  cdpr::studies::Plan plan;
  plan.robot = "cdpr4";
  cdpr::studies::PlanFactor factor;
  factor.name = "F";
  factor.parameter = name_of(e);
  if (e.categorical()) factor.labels = {value, value};
  else factor.levels = {std::stod(value), std::stod(value)};
  plan.factors = {factor};
  cdpr::studies::PlanRun run;
  run.levels = {value};
  if (const auto c = companions().find(e.pattern); c != companions().end()) {
    cdpr::studies::PlanFactor companion;
    companion.name = "G";
    companion.parameter = c->second.first;
    companion.labels = {c->second.second, c->second.second};
    plan.factors.push_back(companion);
    run.levels.push_back(c->second.second);
  }
  cdpr::studies::configure_run(plan, cdpr::core::preset_robot("cdpr4"), &run);
  return cdpr::core::canonical_model(run.robot, run.options);
}

// The model `cdpr point` reports with the flag given.
std::string through_flag(const cdpr::core::ParameterEntry& e, const std::string& value) {
  std::vector<std::string> args = {"point", "--robot", "cdpr4", "--at", "0.5,-0.3,1.0", "--json"};
  switch (e.flag_style) {
    case cdpr::core::FlagStyle::kNone: return "";
    case cdpr::core::FlagStyle::kValue: args.insert(args.end(), {e.flag, value}); break;
    case cdpr::core::FlagStyle::kSwitch:
    case cdpr::core::FlagStyle::kNegatable: args.push_back(value == "on" ? e.flag : "--no-" + e.flag.substr(2)); break;
  }
  if (const auto c = companions().find(e.pattern); c != companions().end()) {
    const cdpr::core::Parameter companion(c->second.first, 4);
    args.insert(args.end(), {companion.entry().flag, c->second.second});
  }
  std::ostringstream out, err;
  REQUIRE(cdpr::app::run_cli(args, out, err) == 0);
  return nlohmann::json::parse(out.str())["model"].dump();
}

}  // namespace

TEST_CASE("every registry entry has a sample value and moves the model", "[parameters]") {
  const std::string preset = cdpr::core::canonical_model(cdpr::core::preset_robot("cdpr4"), {});
  for (const cdpr::core::ParameterEntry& e : cdpr::core::parameter_registry()) {
    INFO(e.pattern);
    REQUIRE(sample_values().count(e.pattern) == 1);
    CHECK(through_registry(e, sample_values().at(e.pattern)) != preset);
  }
  CHECK(sample_values().size() == cdpr::core::parameter_registry().size());
}

TEST_CASE("the flag, the plan factor and the registry give the same model, bit for bit", "[parameters]") {
  int flags = 0;
  for (const cdpr::core::ParameterEntry& e : cdpr::core::parameter_registry()) {
    INFO(e.pattern);
    const std::string value = sample_values().at(e.pattern);
    const std::string expected = through_registry(e, value);
    CHECK(through_plan(e, value) == expected);
    if (e.flag_style == cdpr::core::FlagStyle::kNone) continue;
    CHECK(through_flag(e, value) == expected);
    ++flags;
  }
  // --joint --h --rp --E --mass --winch-z --tension-at --solver --strict --exact-dr --rigid --min-tension --cables
  // --linear-mass --cable-model --law-e2 --law-e3 --controller
  CHECK(flags == 18);
}

TEST_CASE("cable.young_modulus (the flag --E) on a robot with each cable's own E sets every cable", "[parameters]") {
  cdpr::core::Robot robot = cdpr::core::preset_robot("cdpr4");
  cdpr::core::EvaluationOptions options;
  cdpr::core::Parameter("cable.young_modulus[3]", 4).apply(80e9, &robot, &options);
  REQUIRE(robot.young_modulus(2) == 80e9);
  cdpr::core::Parameter("cable.young_modulus", 4).apply(90e9, &robot, &options);
  for (int i = 0; i < 4; ++i) CHECK(robot.young_modulus(i) == 90e9);
  CHECK(robot.cable_young_modulus.empty());
}

TEST_CASE("joint none zeroes h and r_p, and sr or dr on such a design takes Table 1's", "[parameters]") {
  cdpr::core::PulleyDesign pulley{cdpr::core::Joint::kDR, 0.15, 0.035};
  cdpr::core::set_joint(&pulley, cdpr::core::Joint::kSR);
  CHECK((pulley.lever_arm == 0.15 && pulley.radius == 0.035));  // kept
  cdpr::core::set_joint(&pulley, cdpr::core::Joint::kNone);
  CHECK((pulley.lever_arm == 0.0 && pulley.radius == 0.0));
  cdpr::core::set_joint(&pulley, cdpr::core::Joint::kDR);
  const cdpr::core::PulleyDesign table1{cdpr::core::Joint::kDR};
  CHECK((pulley.lever_arm == table1.lever_arm && pulley.radius == table1.radius));
}

TEST_CASE("bad parameter names and values are refused with the name and the limit", "[parameters]") {
  using Catch::Matchers::Contains;
  cdpr::core::Robot robot = cdpr::core::preset_robot("cdpr4");
  cdpr::core::EvaluationOptions options;
  REQUIRE_THROWS_WITH(cdpr::core::Parameter("pulley.levr_arm", 4), Contains("did you mean \"pulley.lever_arm\""));
  REQUIRE_THROWS_WITH(cdpr::core::Parameter("pulleys[5].x", 4), Contains("index 5 must be between 1 and 4"));
  REQUIRE_THROWS_WITH(cdpr::core::Parameter("pulleys[i].z", 4),
                      Contains("i stands for a cable's number, 1 to 4 (e.g. \"pulleys[1].z\")"));
  REQUIRE_THROWS_WITH(cdpr::core::Parameter("winches[1].x", 4), Contains("unknown parameter \"winches[1].x\""));
  REQUIRE_THROWS_WITH(cdpr::core::Parameter("pulley.joint", 4).apply(2.0, &robot, &options),
                      Contains("takes the labels none, sr, dr, not the number 2"));
  REQUIRE_THROWS_WITH(cdpr::core::Parameter("platform_mass", 4).apply(std::string("heavy"), &robot, &options),
                      Contains("takes numbers, not the label \"heavy\""));
  REQUIRE_THROWS_WITH(cdpr::core::Parameter("model.strict", 4).apply(std::string("maybe"), &robot, &options),
                      Contains("\"maybe\" is not one of on, off"));
}
