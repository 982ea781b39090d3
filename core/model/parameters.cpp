#include "core/model/parameters.hpp"

#include <fmt/format.h>
#include <fmt/ranges.h>

#include <cmath>
#include <regex>
#include <stdexcept>

#include "core/robot/frame.hpp"
#include "core/math/rotation.hpp"
#include "core/support/text_suggestion.hpp"

namespace cdpr::core {

void set_joint(PulleyDesign* pulley, Joint joint) {
  const bool was_fixed_point = pulley->lever_arm == 0.0 && pulley->radius == 0.0;
  pulley->joint = joint;
  if (!has_dimensions(joint)) {
    pulley->lever_arm = pulley->radius = 0.0;  // none: the standard model's fixed exit points
  } else if (was_fixed_point) {
    *pulley = PulleyDesign{joint};  // a design without dimensions made sr or dr: Table 1's
  }
}

void set_winch_heights(Robot* robot, double z) {
  if (!robot->vertical_axes()) {
    throw std::invalid_argument("winches.z sets every winch's height: on a robot whose pulleys swivel about tilted axes "
                                "it would move the winches off them; change the dead lengths in the robot file instead");
  }
  if (!robot->floor) robot->floor = Frame(*robot).floor();
  for (Vec3& c : robot->winches) c.z() = z;
}

namespace {

using Entries = std::vector<ParameterEntry>;

bool parse_switch(const std::string& label, const std::string& parameter) {
  if (label == "on" || label == "true") return true;
  if (label == "off" || label == "false") return false;
  throw std::invalid_argument(fmt::format("{}: level \"{}\" is not one of on, off", parameter, label));
}

std::size_t at(int cable) { return static_cast<std::size_t>(cable); }

template <int Axis>
void set_pulley_coordinate(double v, int cable, Robot* r, EvaluationOptions*) {
  const double by = v - r->pulleys[at(cable)][Axis];
  r->pulleys[at(cable)][Axis] = v;
  // The winch stays on the vertical below its pulley; on a tilted axis it moves with the pulley
  // (the dead length kept), so that it stays on that axis.
  if (!r->mount(cable).vertical) r->winches[at(cable)][Axis] += by;
  else if (Axis < 2) r->winches[at(cable)][Axis] = v;
}

// Every cable's pulley design, the robot's and each cable's own.
template <typename Set>
void for_every_pulley(Robot* r, Set set) {
  set(&r->pulley);
  for (PulleyDesign& p : r->cable_pulleys) set(&p);
}

// Cable i's own design, split from the robot's on first use.
PulleyDesign* own_pulley(Robot* r, int cable) {
  if (r->cable_pulleys.empty()) r->cable_pulleys.assign(r->pulleys.size(), r->pulley);
  return &r->cable_pulleys[at(cable)];
}

void add_pulley_entries(Entries* out) {
  out->push_back({"pulley.joint", "", kJointNames.names(), "--joint", FlagStyle::kValue,
                  "pulley joint of every cable: none, sr or dr (default: the robot's)", nullptr,
                  [](const std::string& label, int, Robot* r, EvaluationOptions*) {
                    const Joint joint = parse_joint(label);
                    for_every_pulley(r, [joint](PulleyDesign* p) { set_joint(p, joint); });
                  }});
  out->push_back({"pulley.lever_arm", "m", {}, "--h", FlagStyle::kValue, "pulley lever arm h of every cable, m (default: the robot's; 0.1 on the paper's presets)",
                  [](double v, int, Robot* r, EvaluationOptions*) { for_every_pulley(r, [v](PulleyDesign* p) { p->lever_arm = v; }); }});
  out->push_back({"pulley.radius", "m", {}, "--rp", FlagStyle::kValue, "pulley radius r_p of every cable, m (default: the robot's; 0.0665 on the paper's presets)",
                  [](double v, int, Robot* r, EvaluationOptions*) { for_every_pulley(r, [v](PulleyDesign* p) { p->radius = v; }); }});
  out->push_back({"pulleys[i].joint", "", kJointNames.names(), "", FlagStyle::kNone, "pulley joint of cable i", nullptr,
                  [](const std::string& label, int cable, Robot* r, EvaluationOptions*) {
                    set_joint(own_pulley(r, cable), parse_joint(label));
                  }});
  out->push_back({"pulleys[i].lever_arm", "m", {}, "", FlagStyle::kNone, "pulley lever arm h of cable i, m",
                  [](double v, int cable, Robot* r, EvaluationOptions*) { own_pulley(r, cable)->lever_arm = v; }});
  out->push_back({"pulleys[i].radius", "m", {}, "", FlagStyle::kNone, "pulley radius r_p of cable i, m",
                  [](double v, int cable, Robot* r, EvaluationOptions*) { own_pulley(r, cable)->radius = v; }});
}

template <int Axis>
void set_anchor_coordinate(double v, int cable, Robot* r, EvaluationOptions*) {
  if (r->anchors.empty()) r->anchors.assign(r->pulleys.size(), Vec3::Zero());  // a point mass made rigid
  r->anchors[at(cable)][Axis] = v;
}

template <int Axis>
void set_centre_of_mass(double v, int, Robot* r, EvaluationOptions*) {
  if (r->anchors.empty()) r->anchors.assign(r->pulleys.size(), Vec3::Zero());  // an offset G makes a rigid body
  r->center_of_mass[Axis] = v;
}

template <int Axis>
void set_orientation(double v, int, Robot*, EvaluationOptions* o) {
  Vec3 rpy = o->model.orientation;
  rpy[Axis] = v;
  require_valid_rpy(rpy, "orientation");
  o->model.orientation = rpy;
}

void add_platform_entries(Entries* out) {
  out->push_back({"platform.mass", "kg", {}, "", FlagStyle::kNone, "platform mass M, kg (as platform_mass)",
                  [](double v, int, Robot* r, EvaluationOptions*) { r->platform_mass = v; }});
  const char* axes[] = {"x", "y", "z"};
  void (*anchors[])(double, int, Robot*, EvaluationOptions*) = {&set_anchor_coordinate<0>, &set_anchor_coordinate<1>,
                                                                 &set_anchor_coordinate<2>};
  void (*centre[])(double, int, Robot*, EvaluationOptions*) = {&set_centre_of_mass<0>, &set_centre_of_mass<1>,
                                                                &set_centre_of_mass<2>};
  for (int k = 0; k < 3; ++k) {
    out->push_back({fmt::format("platform.anchors[i].{}", axes[k]), "m", {}, "", FlagStyle::kNone,
                    fmt::format("{} of cable i's anchor b_i in the platform frame, m", axes[k]), anchors[k]});
  }
  for (int k = 0; k < 3; ++k) {
    out->push_back({fmt::format("platform.center_of_mass.{}", axes[k]), "m", {}, "", FlagStyle::kNone,
                    fmt::format("{} of the centre of mass G in the platform frame, m", axes[k]), centre[k]});
  }
  const char* angles[] = {"roll", "pitch", "yaw"};
  void (*orientation[])(double, int, Robot*, EvaluationOptions*) = {&set_orientation<0>, &set_orientation<1>,
                                                                     &set_orientation<2>};
  for (int k = 0; k < 3; ++k) {
    out->push_back({fmt::format("orientation.{}", angles[k]), "rad", {}, "", FlagStyle::kNone,
                    fmt::format("{} of the desired orientation of every pose, rad (--rpy in degrees)", angles[k]),
                    orientation[k]});
  }
}

void add_cable_entries(Entries* out) {
  out->push_back({"cable.young_modulus", "Pa", {}, "--E", FlagStyle::kValue,
                  "Young's modulus of every cable, Pa (default: the robot's, 102.2e9 on cdpr3 and cdpr4; replaces a robot file's "
                  "per-cable values)",
                  [](double v, int, Robot* r, EvaluationOptions*) {
                    r->cable.young_modulus = v;
                    r->cable_young_modulus.clear();  // one E for all
                  }});
  out->push_back({"cable.young_modulus[i]", "Pa", {}, "", FlagStyle::kNone, "Young's modulus of cable i, Pa",
                  [](double v, int cable, Robot* r, EvaluationOptions*) {
                    if (r->cable_young_modulus.empty()) r->cable_young_modulus.assign(r->pulleys.size(), r->cable.young_modulus);
                    r->cable_young_modulus[at(cable)] = v;
                  }});
  out->push_back({"cables[i].length_offset", "m", {}, "", FlagStyle::kNone,
                  "length offset of cable i (its encoder's zero), m: the unstretched length is the commanded one plus it",
                  [](double v, int cable, Robot* r, EvaluationOptions*) {
                    if (r->cable_length_offset.empty()) r->cable_length_offset.assign(r->pulleys.size(), 0.0);
                    r->cable_length_offset[at(cable)] = v;
                  }});
  out->push_back({"cable.diameter", "m", {}, "", FlagStyle::kNone, "cable diameter d_c, m",
                  [](double v, int, Robot* r, EvaluationOptions*) { r->cable.diameter = v; }});
  out->push_back({"cable.max_tension", "N", {}, "", FlagStyle::kNone, "largest allowed tension T_a, N",
                  [](double v, int, Robot* r, EvaluationOptions*) { r->cable.max_tension = v; }});
  out->push_back({"cable.linear_mass", "kg/m", {}, "--linear-mass", FlagStyle::kValue,
                  "mass per metre of unstretched cable, kg/m, read by --cable-model catenary (default: the robot's; "
                  "0 for the presets)",
                  [](double v, int, Robot* r, EvaluationOptions*) { r->cable.linear_mass = v; }});
  out->push_back({"cable.law_e2", "Pa", {}, "--law-e2", FlagStyle::kValue,
                  "cable law's quadratic modulus E2, Pa: t = S (E e + E2 e^2 + E3 e^3), fibre ropes that stiffen "
                  "(MODEL.md §10; default: the robot's, 0 for the presets: the linear law)",
                  [](double v, int, Robot* r, EvaluationOptions*) { r->cable.law_e2 = v; }});
  out->push_back({"cable.law_e3", "Pa", {}, "--law-e3", FlagStyle::kValue,
                  "cable law's cubic modulus E3, Pa (default: the robot's, 0 for the presets)",
                  [](double v, int, Robot* r, EvaluationOptions*) { r->cable.law_e3 = v; }});
}

void add_robot_entries(Entries* out) {
  out->push_back({"platform_mass", "kg", {}, "--mass", FlagStyle::kValue, "platform mass, kg (default: the robot's, 300 on cdpr3 and cdpr4)",
                  [](double v, int, Robot* r, EvaluationOptions*) { r->platform_mass = v; }});
  out->push_back({"gravity", "m/s^2", {}, "", FlagStyle::kNone, "gravity g, m/s^2",
                  [](double v, int, Robot* r, EvaluationOptions*) { r->gravity = v; }});
  out->push_back({"winches.z", "m", {}, "--winch-z", FlagStyle::kValue,
                  "height of every winch's exit point C_i, m (default: the robot's; the workspace floor stays)",
                  [](double v, int, Robot* r, EvaluationOptions*) { set_winch_heights(r, v); }});
  out->push_back({"winches[i].z", "m", {}, "", FlagStyle::kNone, "height of winch i's exit point, m (the floor stays)",
                  [](double v, int cable, Robot* r, EvaluationOptions*) {
                    if (!r->mount(cable).vertical) {
                      throw std::invalid_argument(fmt::format("winches[{}].z: cable {}'s pulley swivels about a tilted axis, "
                                                              "which its winch must stay on; change its dead length in the "
                                                              "robot file instead", cable + 1, cable + 1));
                    }
                    if (!r->floor) r->floor = Frame(*r).floor();
                    r->winches[at(cable)].z() = v;
                  }});
  out->push_back({"pulleys[i].x", "m", {}, "", FlagStyle::kNone, "x of pulley i's swivel point A_i, m (its winch follows)",
                  &set_pulley_coordinate<0>});
  out->push_back({"pulleys[i].y", "m", {}, "", FlagStyle::kNone, "y of pulley i's swivel point A_i, m (its winch follows)",
                  &set_pulley_coordinate<1>});
  out->push_back({"pulleys[i].z", "m", {}, "", FlagStyle::kNone, "height of pulley i's swivel point A_i, m",
                  &set_pulley_coordinate<2>});
  out->push_back({"frame.scale", "", {}, "", FlagStyle::kNone, "factor on every coordinate of pulleys, winches and floor",
                  [](double v, int, Robot* r, EvaluationOptions*) {
                    if (r->floor) *r->floor *= v;
                    if (r->ceiling) *r->ceiling *= v;
                    for (Vec3& a : r->pulleys) a *= v;
                    for (Vec3& c : r->winches) c *= v;
                  }});
}

void add_model_entries(Entries* out) {
  const std::vector<std::string> on_off = {"on", "off"};
  out->push_back({"model.tension_check", "", kTensionCheckNames.names(), "--tension-at", FlagStyle::kValue,
                  "where feasibility checks the tension limits: solved (the equilibrium reached) or desired (p_des)", nullptr,
                  [](const std::string& l, int, Robot*, EvaluationOptions* o) { o->model.tension_check = parse_tension_check(l); }});
  out->push_back({"model.solver", "", kSolverNames.names(), "--solver", FlagStyle::kValue,
                  "DEGM_E solver: newton or paper (the paper's scheme)", nullptr,
                  [](const std::string& l, int, Robot*, EvaluationOptions* o) { o->solver.kind = parse_solver(l); }});
  out->push_back({"model.strict", "", on_off, "--strict", FlagStyle::kNegatable,
                  "feasibility also requires every active tension > 0", nullptr,
                  [](const std::string& l, int, Robot*, EvaluationOptions* o) { o->model.strict = parse_switch(l, "model.strict"); }});
  out->push_back({"model.exact_dr", "", on_off, "--exact-dr", FlagStyle::kSwitch,
                  "exact universal-joint equilibrium (lever arm bisects the cable directions)", nullptr,
                  [](const std::string& l, int, Robot*, EvaluationOptions* o) { o->model.exact_dr = parse_switch(l, "model.exact_dr"); }});
  out->push_back({"model.rigid", "", on_off, "--rigid", FlagStyle::kSwitch, "rigid cables (no elasticity): the DGM_E alone",
                  nullptr, [](const std::string& l, int, Robot*, EvaluationOptions* o) {
                    o->model.elastic = !parse_switch(l, "model.rigid");
                  }});
  out->push_back({"model.min_tension", "N", {}, "--min-tension", FlagStyle::kValue,
                  "rigid platforms: feasibility also requires every tension >= this; compensate --cables all and rigid "
                  "platforms: the lower bound of the planned tensions, N (default 0)",
                  [](double v, int, Robot*, EvaluationOptions* o) {
                    if (!(v >= 0.0) || !std::isfinite(v)) {
                      throw std::invalid_argument(fmt::format("model.min_tension = {} N must be finite and >= 0", v));
                    }
                    o->model.min_tension = v;
                  }});
  out->push_back({"model.cables", "", kCableModelNames.names(), "--cables", FlagStyle::kValue,
                  "best3: the paper's model, the three cables of smallest error; all: every cable in the elastic "
                  "equilibrium, slack ones at zero (MODEL.md §8)",
                  nullptr, [](const std::string& l, int, Robot*, EvaluationOptions* o) { o->model.cables = parse_cable_model(l); }});
  out->push_back({"model.controller", "", kControllerNames.names(), "--controller", FlagStyle::kValue,
                  "how the commanded lengths come from the standard model: standard (the paper's L_TS) or "
                  "pretensioned (tensions planned at p_des between --min-tension and T_a by Pott's closed form, "
                  "L0 = L_TS / (1 + e(t*)); fully constrained robots, MODEL.md §11)",
                  nullptr, [](const std::string& l, int, Robot*, EvaluationOptions* o) { o->model.controller = parse_controller(l); }});
  out->push_back({"model.cable", "", kCableShapeNames.names(), "--cable-model", FlagStyle::kValue,
                  "straight: the paper's cables; catenary: each cable's useful part an elastic catenary under its "
                  "weight (cable.linear_mass; docs/sag.md)",
                  nullptr, [](const std::string& l, int, Robot*, EvaluationOptions* o) { o->model.cable_shape = parse_cable_shape(l); }});
}

Entries make_registry() {
  Entries entries;
  add_pulley_entries(&entries);
  add_cable_entries(&entries);
  add_robot_entries(&entries);
  add_platform_entries(&entries);
  add_model_entries(&entries);
  return entries;
}

[[noreturn]] void unknown_parameter(const std::string& name) {
  const std::vector<std::string> patterns = Parameter::patterns();
  throw std::invalid_argument(fmt::format("unknown parameter \"{}\"{}; the parameters are {}", name,
                                          did_you_mean(name, patterns), fmt::join(patterns, ", ")));
}

}  // namespace

const std::vector<ParameterEntry>& parameter_registry() {
  static const Entries entries = make_registry();
  return entries;
}

std::vector<std::string> Parameter::patterns() {
  std::vector<std::string> out;
  for (const ParameterEntry& e : parameter_registry()) out.push_back(e.pattern);
  return out;
}

Parameter::Parameter(const std::string& name, int cable_count) : name_(name) {
  // "pulleys[12].x" is the entry "pulleys[i].x" for cable 12.
  static const std::regex indexed(R"(^([a-z_.]+)\[(\d+)\](.*)$)");
  std::smatch m;
  const bool has_index = std::regex_match(name, m, indexed);
  const std::string pattern = has_index ? std::string(m[1]) + "[i]" + std::string(m[3]) : name;
  for (const ParameterEntry& e : parameter_registry()) {
    if (e.pattern == pattern) entry_ = &e;
  }
  if (entry_ == nullptr) unknown_parameter(name);
  // The registry's own pattern, "pulleys[i].z", names no cable (found by fuzzing: it was
  // applied to cable -1).
  if (!has_index && pattern.find("[i]") != std::string::npos) {
    std::string example = pattern;
    example.replace(example.find("[i]"), 3, "[1]");
    throw std::invalid_argument(fmt::format("parameter \"{}\": i stands for a cable's number, 1 to {} (e.g. \"{}\")",
                                            name, cable_count, example));
  }
  if (!has_index) return;
  // Digits beyond an int (found by fuzzing: std::stoi threw out_of_range) are out of range too.
  const std::string digits = m[2];
  const int index = digits.size() > 6 ? -1 : std::stoi(digits);
  if (index < 1 || index > cable_count) {
    throw std::invalid_argument(fmt::format("parameter \"{}\": index {} must be between 1 and {} (the cables)", name,
                                            digits, cable_count));
  }
  cable_ = index - 1;
}

void Parameter::apply(double value, Robot* robot, EvaluationOptions* options) const {
  if (categorical()) {
    throw std::invalid_argument(fmt::format("parameter {} takes the labels {}, not the number {}", name_,
                                            fmt::join(labels(), ", "), value));
  }
  entry_->set_number(value, cable_, robot, options);
}

void Parameter::apply(const std::string& label, Robot* robot, EvaluationOptions* options) const {
  if (!categorical()) {
    throw std::invalid_argument(fmt::format("parameter {} takes numbers, not the label \"{}\"", name_, label));
  }
  entry_->set_label(label, cable_, robot, options);
}

}  // namespace cdpr::core
