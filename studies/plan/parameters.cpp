#include "studies/plan/parameters.hpp"

#include <fmt/format.h>
#include <fmt/ranges.h>

#include <regex>
#include <stdexcept>

#include "core/frame.hpp"
#include "studies/text_suggestion.hpp"

namespace cdpr::studies {

namespace {

// The names without an index; the indexed ones are parsed below.
const std::vector<std::string>& plain_names() {
  static const std::vector<std::string> names = {
      "pulley.joint", "pulley.lever_arm", "pulley.radius", "cable.young_modulus", "cable.diameter",
      "cable.max_tension", "platform_mass", "gravity", "winches.z", "frame.scale", "model.strict",
      "model.tension_check", "model.exact_dr"};
  return names;
}

bool parse_switch(const std::string& label, const std::string& parameter) {
  if (label == "on" || label == "true") return true;
  if (label == "off" || label == "false") return false;
  throw std::invalid_argument(fmt::format("{}: level \"{}\" is not one of on, off", parameter, label));
}

// The winches' exit points move; the workspace floor stays where it was.
void keep_floor(core::Robot* robot) {
  if (!robot->floor) robot->floor = core::Frame(*robot).floor();
}

}  // namespace

std::vector<std::string> Parameter::patterns() {
  std::vector<std::string> out = plain_names();
  for (const char* indexed : {"cable.young_modulus[i]", "winches[i].z", "pulleys[i].x", "pulleys[i].y", "pulleys[i].z"}) {
    out.push_back(indexed);
  }
  return out;
}

Parameter::Parameter(const std::string& name, int cable_count) : name_(name) {
  static const std::vector<Target> plain_targets = {
      Target::kJoint, Target::kLeverArm, Target::kRadius, Target::kYoungModulus, Target::kDiameter,
      Target::kMaxTension, Target::kMass, Target::kGravity, Target::kWinchesZ, Target::kFrameScale,
      Target::kStrict, Target::kTensionCheck, Target::kExactDr};
  const std::vector<std::string>& plain = plain_names();
  for (std::size_t i = 0; i < plain.size(); ++i) {
    if (name == plain[i]) {
      target_ = plain_targets[i];
      return;
    }
  }
  std::smatch m;
  static const std::regex indexed(R"((cable\.young_modulus|winches|pulleys)\[(\d+)\](?:\.([xyz]))?)");
  if (!std::regex_match(name, m, indexed)) {
    throw std::invalid_argument(fmt::format("unknown parameter \"{}\"{}; the parameters are {}", name,
                                            did_you_mean(name, patterns()), fmt::join(patterns(), ", ")));
  }
  const std::string base = m[1], axis = m[3];
  // Digits beyond an int (found by fuzzing: std::stoi threw out_of_range) are out of range too.
  const std::string digits = m[2];
  const int index = digits.size() > 6 ? -1 : std::stoi(digits);
  if (index < 1 || index > cable_count) {
    throw std::invalid_argument(fmt::format("parameter \"{}\": index {} must be between 1 and {} (the cables)", name,
                                            digits, cable_count));
  }
  index_ = index - 1;
  if (base == "cable.young_modulus" && axis.empty()) {
    target_ = Target::kCableYoungModulus;
  } else if (base == "winches" && axis == "z") {
    target_ = Target::kWinchZ;
  } else if (base == "pulleys" && !axis.empty()) {
    target_ = Target::kPulleyCoordinate;
    axis_ = axis[0] - 'x';
  } else {
    throw std::invalid_argument(fmt::format("unknown parameter \"{}\"{}; the parameters are {}", name,
                                            did_you_mean(name, patterns()), fmt::join(patterns(), ", ")));
  }
}

bool Parameter::categorical() const {
  return target_ == Target::kJoint || target_ == Target::kStrict || target_ == Target::kTensionCheck ||
         target_ == Target::kExactDr;
}

std::vector<std::string> Parameter::labels() const {
  switch (target_) {
    case Target::kJoint: return {"none", "sr", "dr"};
    case Target::kTensionCheck: return {"solved", "desired"};
    case Target::kStrict:
    case Target::kExactDr: return {"on", "off"};
    default: return {};
  }
}

void Parameter::apply(const std::string& label, core::Robot* robot, core::EvaluationOptions* options) const {
  switch (target_) {
    case Target::kJoint: {
      robot->pulley.joint = core::parse_joint(label);
      if (robot->pulley.joint == core::Joint::kNone) robot->pulley.lever_arm = robot->pulley.radius = 0.0;
      return;
    }
    case Target::kTensionCheck: options->model.tension_check = core::parse_tension_check(label); return;
    case Target::kStrict: options->model.strict = parse_switch(label, name_); return;
    case Target::kExactDr: options->model.exact_dr = parse_switch(label, name_); return;
    default:
      throw std::invalid_argument(fmt::format("parameter {} takes numbers, not the label \"{}\"", name_, label));
  }
}

void Parameter::apply(double value, core::Robot* robot, core::EvaluationOptions* options) const {
  (void)options;
  switch (target_) {
    case Target::kLeverArm: robot->pulley.lever_arm = value; return;
    case Target::kRadius: robot->pulley.radius = value; return;
    case Target::kYoungModulus:
      robot->cable.young_modulus = value;
      for (double& e : robot->cable_young_modulus) e = value;
      return;
    case Target::kCableYoungModulus:
      if (robot->cable_young_modulus.empty()) robot->cable_young_modulus.assign(robot->pulleys.size(), robot->cable.young_modulus);
      robot->cable_young_modulus[static_cast<std::size_t>(index_)] = value;
      return;
    case Target::kDiameter: robot->cable.diameter = value; return;
    case Target::kMaxTension: robot->cable.max_tension = value; return;
    case Target::kMass: robot->platform_mass = value; return;
    case Target::kGravity: robot->gravity = value; return;
    case Target::kWinchesZ:
      keep_floor(robot);
      for (core::Vec3& c : robot->winches) c.z() = value;
      return;
    case Target::kWinchZ:
      keep_floor(robot);
      robot->winches[static_cast<std::size_t>(index_)].z() = value;
      return;
    case Target::kPulleyCoordinate:
      robot->pulleys[static_cast<std::size_t>(index_)][axis_] = value;
      if (axis_ < 2) robot->winches[static_cast<std::size_t>(index_)][axis_] = value;  // on the vertical below it
      return;
    case Target::kFrameScale:
      if (robot->floor) *robot->floor *= value;
      for (core::Vec3& a : robot->pulleys) a *= value;
      for (core::Vec3& c : robot->winches) c *= value;
      return;
    default:
      throw std::invalid_argument(fmt::format("parameter {} takes the labels {}, not the number {}", name_,
                                              fmt::join(labels(), ", "), value));
  }
}

}  // namespace cdpr::studies
