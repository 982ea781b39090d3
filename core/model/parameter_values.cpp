// Parameter::value: the number a registry parameter has on a robot, the registry's setters
// read back (calibration starts from the nominal values, and reports them).
#include <fmt/format.h>

#include <map>
#include <stdexcept>

#include "core/model/parameters.hpp"

namespace cdpr::core {

namespace {

using Getter = double (*)(const Robot& robot, const EvaluationOptions& options, int cable);

std::size_t index(int cable) { return static_cast<std::size_t>(cable); }

// The one value every cable shares, or an error naming the per-cable parameter to use.
template <typename Of>
double shared_value(const Robot& robot, const char* name, const char* per_cable, Of of) {
  const double first = of(0);
  for (int i = 1; i < robot.cable_count(); ++i) {
    if (of(i) != first) {
      throw std::invalid_argument(fmt::format("{} has no single value: the cables differ (cable 1: {}, cable {}: {}); use {}",
                                              name, first, i + 1, of(i), per_cable));
    }
  }
  return first;
}

const std::map<std::string, Getter>& getters() {
  static const std::map<std::string, Getter> table = {
      {"pulley.lever_arm", [](const Robot& r, const EvaluationOptions&, int) {
         return shared_value(r, "pulley.lever_arm", "pulleys[i].lever_arm", [&r](int i) { return r.pulley_of(i).lever_arm; });
       }},
      {"pulley.radius", [](const Robot& r, const EvaluationOptions&, int) {
         return shared_value(r, "pulley.radius", "pulleys[i].radius", [&r](int i) { return r.pulley_of(i).radius; });
       }},
      {"pulleys[i].lever_arm", [](const Robot& r, const EvaluationOptions&, int i) { return r.pulley_of(i).lever_arm; }},
      {"pulleys[i].radius", [](const Robot& r, const EvaluationOptions&, int i) { return r.pulley_of(i).radius; }},
      {"platform.mass", [](const Robot& r, const EvaluationOptions&, int) { return r.platform_mass; }},
      {"platform_mass", [](const Robot& r, const EvaluationOptions&, int) { return r.platform_mass; }},
      {"platform.anchors[i].x", [](const Robot& r, const EvaluationOptions&, int i) { return r.anchor(i).x(); }},
      {"platform.anchors[i].y", [](const Robot& r, const EvaluationOptions&, int i) { return r.anchor(i).y(); }},
      {"platform.anchors[i].z", [](const Robot& r, const EvaluationOptions&, int i) { return r.anchor(i).z(); }},
      {"platform.center_of_mass.x", [](const Robot& r, const EvaluationOptions&, int) { return r.center_of_mass.x(); }},
      {"platform.center_of_mass.y", [](const Robot& r, const EvaluationOptions&, int) { return r.center_of_mass.y(); }},
      {"platform.center_of_mass.z", [](const Robot& r, const EvaluationOptions&, int) { return r.center_of_mass.z(); }},
      {"orientation.roll", [](const Robot&, const EvaluationOptions& o, int) { return o.model.orientation.x(); }},
      {"orientation.pitch", [](const Robot&, const EvaluationOptions& o, int) { return o.model.orientation.y(); }},
      {"orientation.yaw", [](const Robot&, const EvaluationOptions& o, int) { return o.model.orientation.z(); }},
      {"cable.young_modulus", [](const Robot& r, const EvaluationOptions&, int) {
         return shared_value(r, "cable.young_modulus", "cable.young_modulus[i]", [&r](int i) { return r.young_modulus(i); });
       }},
      {"cable.young_modulus[i]", [](const Robot& r, const EvaluationOptions&, int i) { return r.young_modulus(i); }},
      {"cables[i].length_offset", [](const Robot& r, const EvaluationOptions&, int i) { return r.length_offset(i); }},
      {"cable.diameter", [](const Robot& r, const EvaluationOptions&, int) { return r.cable.diameter; }},
      {"cable.max_tension", [](const Robot& r, const EvaluationOptions&, int) { return r.cable.max_tension; }},
      {"cable.linear_mass", [](const Robot& r, const EvaluationOptions&, int) { return r.cable.linear_mass; }},
      {"cable.law_e2", [](const Robot& r, const EvaluationOptions&, int) { return r.cable.law_e2; }},
      {"cable.law_e3", [](const Robot& r, const EvaluationOptions&, int) { return r.cable.law_e3; }},
      {"gravity", [](const Robot& r, const EvaluationOptions&, int) { return r.gravity; }},
      {"winches.z", [](const Robot& r, const EvaluationOptions&, int) {
         return shared_value(r, "winches.z", "winches[i].z", [&r](int i) { return r.winches[index(i)].z(); });
       }},
      {"winches[i].z", [](const Robot& r, const EvaluationOptions&, int i) { return r.winches[index(i)].z(); }},
      {"pulleys[i].x", [](const Robot& r, const EvaluationOptions&, int i) { return r.pulleys[index(i)].x(); }},
      {"pulleys[i].y", [](const Robot& r, const EvaluationOptions&, int i) { return r.pulleys[index(i)].y(); }},
      {"pulleys[i].z", [](const Robot& r, const EvaluationOptions&, int i) { return r.pulleys[index(i)].z(); }},
      {"model.min_tension", [](const Robot&, const EvaluationOptions& o, int) { return o.model.min_tension; }},
  };
  return table;
}

}  // namespace

double Parameter::value(const Robot& robot, const EvaluationOptions& options) const {
  if (categorical()) throw std::invalid_argument(fmt::format("parameter {} takes labels and has no numeric value", name_));
  const auto getter = getters().find(entry_->pattern);
  if (getter == getters().end()) {
    throw std::invalid_argument(fmt::format("parameter {} is a factor on the robot, not a value of it (identify the "
                                            "coordinates it scales instead)", name_));
  }
  return getter->second(robot, options, cable_);
}

}  // namespace cdpr::core
