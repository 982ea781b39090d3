#include "core/robot/robot_file.hpp"

#include <fmt/format.h>

#include <fstream>
#include <nlohmann/json.hpp>
#include <set>
#include <sstream>
#include <stdexcept>

#include "core/support/field_count.hpp"

namespace cdpr::core {

namespace {

using nlohmann::json;

void reject_unknown_keys(const json& object, const std::string& where,
                         const std::set<std::string>& known) {
  for (auto it = object.begin(); it != object.end(); ++it) {
    if (!known.count(it.key())) {
      std::string list;
      for (const auto& k : known) list += (list.empty() ? "" : ", ") + k;
      throw std::invalid_argument(
          fmt::format("{}: unknown key \"{}\" (expected one of: {})", where, it.key(), list));
    }
  }
}

const json& require_key(const json& object, const std::string& key, const std::string& where) {
  auto it = object.find(key);
  if (it == object.end()) {
    throw std::invalid_argument(fmt::format("{}: missing required key \"{}\"", where, key));
  }
  return *it;
}

double read_number(const json& value, const std::string& where) {
  if (!value.is_number()) {
    throw std::invalid_argument(fmt::format("{} must be a number, got {}", where, value.dump()));
  }
  return value.get<double>();
}

std::vector<Vec3> read_points(const json& value, const std::string& where) {
  if (!value.is_array()) {
    throw std::invalid_argument(
        fmt::format("{} must be an array of [x, y, z] points, got {}", where, value.dump()));
  }
  std::vector<Vec3> points;
  for (std::size_t i = 0; i < value.size(); ++i) {
    const json& p = value[i];
    const std::string name = fmt::format("{}[{}]", where, i);
    if (!p.is_array() || p.size() != 3) {
      throw std::invalid_argument(fmt::format("{} must be [x, y, z], got {}", name, p.dump()));
    }
    points.emplace_back(read_number(p[0], name + "[0]"), read_number(p[1], name + "[1]"),
                        read_number(p[2], name + "[2]"));
  }
  return points;
}

CableSpec read_cable(const json& cable, const std::string& where) {
  if (!cable.is_object()) throw std::invalid_argument(fmt::format("{} must be an object", where));
  reject_unknown_keys(cable, where, {"young_modulus", "diameter", "max_tension", "linear_mass", "law_e2", "law_e3",
                                     "young_modulus_per_cable", "length_offset_per_cable", "min_tension"});
  CableSpec spec;
  spec.young_modulus = read_number(require_key(cable, "young_modulus", where), where + ".young_modulus");
  spec.diameter = read_number(require_key(cable, "diameter", where), where + ".diameter");
  spec.max_tension = read_number(require_key(cable, "max_tension", where), where + ".max_tension");
  if (cable.contains("linear_mass")) spec.linear_mass = read_number(cable["linear_mass"], where + ".linear_mass");
  if (cable.contains("law_e2")) spec.law_e2 = read_number(cable["law_e2"], where + ".law_e2");
  if (cable.contains("law_e3")) spec.law_e3 = read_number(cable["law_e3"], where + ".law_e3");
  if (cable.contains("min_tension")) spec.min_tension = read_number(cable["min_tension"], where + ".min_tension");
  return spec;
}

PulleyDesign read_pulley(const json& pulley, const std::string& where) {
  if (!pulley.is_object()) throw std::invalid_argument(fmt::format("{} must be an object", where));
  reject_unknown_keys(pulley, where, {"joint", "lever_arm", "radius"});
  const json& joint = require_key(pulley, "joint", where);
  if (!joint.is_string()) {
    throw std::invalid_argument(fmt::format("{}.joint must be a string, got {}", where, joint.dump()));
  }
  PulleyDesign design;
  design.joint = parse_joint(joint.get<std::string>());
  design.lever_arm = read_number(require_key(pulley, "lever_arm", where), where + ".lever_arm");
  design.radius = read_number(require_key(pulley, "radius", where), where + ".radius");
  return design;
}

}  // namespace

namespace {

json parse_document(const std::string& text, const std::string& source) {
  json doc;
  try {
    doc = json::parse(text);
  } catch (const json::exception& e) {  // a syntax error, or a number beyond a double (found by fuzzing)
    throw std::invalid_argument(fmt::format("{}: malformed JSON: {}", source, e.what()));
  }
  if (!doc.is_object()) {
    throw std::invalid_argument(fmt::format("{}: a robot file must hold a JSON object", source));
  }
  reject_unknown_keys(doc, source,
                      {"name", "pulleys", "winches", "axes", "platform_mass", "platform", "gravity", "cable", "pulley",
                       "floor", "ceiling", "sources"});
  return doc;
}

// "platform_mass" for a point mass, or "platform": {mass, anchors, center_of_mass} for a rigid one.
void read_platform(const json& doc, const std::string& source, Robot* robot) {
  if (doc.contains("platform_mass") && doc.contains("platform")) {
    throw std::invalid_argument(fmt::format("{}: give platform_mass (a point mass) or platform (a rigid body), not both",
                                            source));
  }
  if (!doc.contains("platform")) {
    robot->platform_mass = read_number(require_key(doc, "platform_mass", source), source + ": platform_mass");
    return;
  }
  const json& platform = doc["platform"];
  const std::string where = source + ": platform";
  if (!platform.is_object()) throw std::invalid_argument(fmt::format("{} must be an object", where));
  reject_unknown_keys(platform, where, {"mass", "anchors", "center_of_mass"});
  robot->platform_mass = read_number(require_key(platform, "mass", where), where + ".mass");
  robot->anchors = read_points(require_key(platform, "anchors", where), where + ".anchors");
  if (robot->anchors.empty()) throw std::invalid_argument(fmt::format("{}.anchors must give one anchor per cable", where));
  if (platform.contains("center_of_mass")) {
    robot->center_of_mass = read_points(json::array({platform["center_of_mass"]}), where + ".center_of_mass").front();
  }
}

// "pulley": one design for every cable, or an array of one design per cable.
void read_pulleys(const json& doc, const std::string& source, Robot* robot) {
  const json& pulley = require_key(doc, "pulley", source);
  if (!pulley.is_array()) {
    robot->pulley = read_pulley(pulley, source + ": pulley");
    return;
  }
  for (std::size_t i = 0; i < pulley.size(); ++i) {
    robot->cable_pulleys.push_back(read_pulley(pulley[i], fmt::format("{}: pulley[{}]", source, i + 1)));
  }
  if (robot->cable_pulleys.empty()) throw std::invalid_argument(fmt::format("{}: pulley must not be an empty array", source));
  robot->pulley = robot->cable_pulleys.front();
}

// cable.KEY: an array of numbers, one per cable, into *out (left empty when absent).
void read_per_cable(const json& cable, const std::string& key, const std::string& source, std::vector<double>* out) {
  if (!cable.contains(key)) return;
  const json& values = cable[key];
  const std::string where = source + ": cable." + key;
  if (!values.is_array()) throw std::invalid_argument(fmt::format("{} must be an array of numbers, one per cable", where));
  for (std::size_t i = 0; i < values.size(); ++i) out->push_back(read_number(values[i], fmt::format("{}[{}]", where, i + 1)));
}

void read_cables(const json& doc, const std::string& source, Robot* robot) {
  robot->cable = read_cable(require_key(doc, "cable", source), source + ": cable");
  read_per_cable(doc["cable"], "young_modulus_per_cable", source, &robot->cable_young_modulus);
  read_per_cable(doc["cable"], "length_offset_per_cable", source, &robot->cable_length_offset);
}

// "sources": {field: where its value came from}, as an importer writes it.
void read_sources(const json& doc, const std::string& source, Robot* robot) {
  if (!doc.contains("sources")) return;
  const json& sources = doc["sources"];
  if (!sources.is_object()) throw std::invalid_argument(fmt::format("{}: sources must be an object of strings", source));
  for (auto it = sources.begin(); it != sources.end(); ++it) {
    if (!it.value().is_string()) {
      throw std::invalid_argument(fmt::format("{}: sources.{} must be a string, got {}", source, it.key(), it.value().dump()));
    }
    robot->sources.emplace_back(it.key(), it.value().get<std::string>());
  }
}

}  // namespace

Robot parse_robot_json(const std::string& text, const std::string& source) {
  const json doc = parse_document(text, source);
  Robot robot;
  const json& name = require_key(doc, "name", source);
  if (!name.is_string()) {
    throw std::invalid_argument(fmt::format("{}: name must be a string, got {}", source, name.dump()));
  }
  robot.name = name.get<std::string>();
  robot.pulleys = read_points(require_key(doc, "pulleys", source), source + ": pulleys");
  robot.winches = read_points(require_key(doc, "winches", source), source + ": winches");
  read_platform(doc, source, &robot);
  if (doc.contains("gravity")) robot.gravity = read_number(doc["gravity"], source + ": gravity");
  if (doc.contains("floor")) robot.floor = read_number(doc["floor"], source + ": floor");
  if (doc.contains("ceiling")) robot.ceiling = read_number(doc["ceiling"], source + ": ceiling");
  if (doc.contains("axes")) robot.pulley_axes = read_points(doc["axes"], source + ": axes");
  read_sources(doc, source, &robot);
  read_cables(doc, source, &robot);
  read_pulleys(doc, source, &robot);
  try {
    validate(robot);
  } catch (const std::invalid_argument& e) {
    throw std::invalid_argument(fmt::format("{}: {}", source, e.what()));
  }
  return robot;
}

Robot load_robot_file(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw std::invalid_argument(fmt::format("cannot read robot file \"{}\"", path));
  std::ostringstream text;
  text << in.rdbuf();
  return parse_robot_json(text.str(), path);
}

// A field added to one of these structs must be written below (and read above), and counted.
static_assert(field_count<Robot>() == 16, "write every Robot field in robot_to_json");
static_assert(field_count<CableSpec>() == 7, "write every CableSpec field in robot_to_json");
static_assert(field_count<PulleyDesign>() == 3, "write every PulleyDesign field in robot_to_json");

namespace {

json points_json(const std::vector<Vec3>& v) {
  json array = json::array();
  for (const Vec3& p : v) array.push_back({p.x(), p.y(), p.z()});
  return array;
}

json pulley_json(const PulleyDesign& p) {
  return {{"joint", to_string(p.joint)}, {"lever_arm", p.lever_arm}, {"radius", p.radius}};
}

}  // namespace

std::string robot_to_json(const Robot& robot) {
  json doc = {{"name", robot.name},
              {"pulleys", points_json(robot.pulleys)},
              {"winches", points_json(robot.winches)},
              {"gravity", robot.gravity},
              {"cable",
               {{"young_modulus", robot.cable.young_modulus},
                {"diameter", robot.cable.diameter},
                {"max_tension", robot.cable.max_tension}}},
              {"pulley", pulley_json(robot.pulley)}};
  if (robot.cable.linear_mass != 0.0) doc["cable"]["linear_mass"] = robot.cable.linear_mass;  // weightless: as before
  if (robot.cable.law_e2 != 0.0) doc["cable"]["law_e2"] = robot.cable.law_e2;  // the linear law: as before
  if (robot.cable.law_e3 != 0.0) doc["cable"]["law_e3"] = robot.cable.law_e3;
  if (robot.cable.min_tension != 0.0) doc["cable"]["min_tension"] = robot.cable.min_tension;
  if (robot.rigid_platform()) {
    const Vec3& c = robot.center_of_mass;
    doc["platform"] = {{"mass", robot.platform_mass}, {"anchors", points_json(robot.anchors)}, {"center_of_mass", {c.x(), c.y(), c.z()}}};
  } else {
    doc["platform_mass"] = robot.platform_mass;
  }
  if (!robot.cable_pulleys.empty()) {
    doc["pulley"] = json::array();
    for (const PulleyDesign& p : robot.cable_pulleys) doc["pulley"].push_back(pulley_json(p));
  }
  if (robot.floor) doc["floor"] = *robot.floor;
  if (robot.ceiling) doc["ceiling"] = *robot.ceiling;
  if (!robot.pulley_axes.empty()) doc["axes"] = points_json(robot.pulley_axes);
  if (!robot.sources.empty()) {
    doc["sources"] = json::object();
    for (const auto& [field, origin] : robot.sources) doc["sources"][field] = origin;
  }
  if (!robot.cable_young_modulus.empty()) doc["cable"]["young_modulus_per_cable"] = robot.cable_young_modulus;
  if (!robot.cable_length_offset.empty()) doc["cable"]["length_offset_per_cable"] = robot.cable_length_offset;
  // Text that is not UTF-8 (a name or a source of an imported file, found by fuzzing) is
  // written as U+FFFD rather than refused: the file stays valid JSON.
  return doc.dump(2, ' ', false, json::error_handler_t::replace);
}

Robot robot_from_spec(const std::string& preset_or_path) {
  for (const std::string& name : preset_names()) {
    if (preset_or_path == name) return preset_robot(name);
  }
  return load_robot_file(preset_or_path);
}

}  // namespace cdpr::core
