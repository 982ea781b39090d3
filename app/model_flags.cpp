#include "app/model_flags.hpp"

#include <fmt/format.h>

#include <cmath>
#include <stdexcept>

#include "core/cable/cable_law.hpp"
#include "core/robot/robot_file.hpp"
#include "studies/text_input.hpp"

namespace cdpr::app {

namespace {

// "--strict" is on for the paper's studies and off elsewhere: say which.
std::string flag_help(const core::ParameterEntry& entry, const core::ModelOptions& defaults) {
  if (entry.pattern == "model.strict") return fmt::format("{} (default here: {})", entry.help, defaults.strict ? "on" : "off");
  return entry.help;
}

void add_flag(CLI::App& app, ModelFlags::Given* given, const std::string& help) {
  const core::ParameterEntry& e = *given->entry;
  switch (e.flag_style) {
    case core::FlagStyle::kNone: return;
    case core::FlagStyle::kValue:
      if (e.categorical()) {
        app.add_option(e.flag, given->label, help);
      } else {
        app.add_option(e.flag, given->number, help);
      }
      return;
    case core::FlagStyle::kSwitch:
      app.add_flag_callback(e.flag, [given] { given->label = "on"; }, help);
      return;
    case core::FlagStyle::kNegatable:
      app.add_flag_function(e.flag + ",!--no-" + e.flag.substr(2),
                            [given](std::int64_t count) { given->label = count > 0 ? "on" : "off"; }, help);
      return;
  }
}

// Applies every flag given for the registry's robot (or option) entries, in registry order.
void apply_given(const std::deque<ModelFlags::Given>& given, bool options, core::Robot* robot,
                 core::EvaluationOptions* evaluation) {
  for (const ModelFlags::Given& g : given) {
    if (g.entry->option() != options) continue;
    const core::Parameter parameter(g.entry->pattern, robot->cable_count());
    if (g.number) parameter.apply(*g.number, robot, evaluation);
    if (g.label) parameter.apply(*g.label, robot, evaluation);
  }
}

}  // namespace

void ModelFlags::add_to(CLI::App& app, const std::vector<std::string>& hidden) {
  app.add_option("--robot", robot, robot_choices())->capture_default_str();
  for (const core::ParameterEntry& entry : core::parameter_registry()) {
    if (entry.flag_style == core::FlagStyle::kNone) continue;
    given.push_back({&entry, std::nullopt, std::nullopt});
    add_flag(app, &given.back(), flag_help(entry, defaults));
  }
  app.add_option("--rpy", rpy,
                 "desired orientation of a rigid platform: ROLL,PITCH,YAW in degrees, R = Rz(yaw) Ry(pitch) Rx(roll) "
                 "(default 0,0,0)");
  for (const std::string& flag : hidden) app.get_option(flag)->group("");
}

std::string robot_choices() {
  std::string presets;
  for (const std::string& name : core::preset_names()) presets += (presets.empty() ? "" : ", ") + name;
  return "a preset (" + presets + ") or a robot file (JSON)";
}

core::Robot ModelFlags::robot_model() const {
  core::Robot model = core::robot_from_spec(robot);
  core::EvaluationOptions unused;
  apply_given(given, false, &model, &unused);
  core::validate(model);
  return model;
}

core::EquilibriumModel ModelFlags::equilibrium_model() const { return core::EquilibriumModel(robot_model(), evaluation_options()); }

core::EvaluationOptions ModelFlags::evaluation_options() const {
  core::EvaluationOptions options;
  options.model = defaults;
  core::Robot unused = core::preset_robot("cdpr4");
  apply_given(given, true, &unused, &options);
  if (rpy) {
    const std::vector<double> degrees = studies::parse_numbers(*rpy, 3, "--rpy", "ROLL,PITCH,YAW in degrees");
    const char* angles[] = {"orientation.roll", "orientation.pitch", "orientation.yaw"};
    for (int k = 0; k < 3; ++k) core::Parameter(angles[k], 0).apply(degrees[k] * M_PI / 180.0, &unused, &options);
  }
  return options;
}

namespace {

std::string describe_pulleys(const core::Robot& robot, const core::EvaluationOptions& options) {
  if (!robot.cable_pulleys.empty()) return "per cable";
  std::string pulley = core::to_string(robot.pulley.joint);
  if (robot.pulley.joint != core::Joint::kNone) {
    pulley += fmt::format(" h = {:g} mm, r_p = {:g} mm", robot.pulley.lever_arm * 1e3,
                          robot.pulley.radius * 1e3);
    if (core::has_exact_equilibrium(robot.pulley.joint) && options.model.exact_dr) pulley += " (exact)";
  }
  return pulley;
}

std::string describe_platform(const core::Robot& robot, const core::EvaluationOptions& options) {
  if (!robot.rigid_platform()) return "";
  const core::Vec3& c = robot.center_of_mass;
  const core::Vec3 rpy = options.model.orientation * 180.0 / M_PI;
  std::string out = fmt::format(", rigid platform (G at ({:g}, {:g}, {:g}) m, desired roll/pitch/yaw {:g}/{:g}/{:g} deg",
                                c.x(), c.y(), c.z(), rpy.x(), rpy.y(), rpy.z());
  if (options.model.min_tension > 0.0) out += fmt::format(", tensions >= {:g} N", options.model.min_tension);
  return out + ")";
}

}  // namespace

std::string describe(const core::Robot& robot, const core::EvaluationOptions& options) {
  const std::string pulley = describe_pulleys(robot, options);
  std::string conventions = (options.model.strict ? ", strict" : "") + describe_platform(robot, options);
  if (options.model.cables == core::CableModel::kAll) conventions += ", every cable in the equilibrium";
  if (options.model.tension_check != core::TensionCheck::kSolvedPose) {
    conventions += ", tensions checked at the " + core::to_string(options.model.tension_check) + " pose";
  }
  if (robot.floor) conventions += fmt::format(", winches at z = {:g} m", robot.winches.front().z());
  if (options.model.cable_shape == core::CableShape::kCatenary) {
    conventions += fmt::format(", catenary cables of {:g} kg/m", robot.cable.linear_mass);
  }
  if (robot.cable.polynomial_law()) conventions += ", " + core::describe_cable_law(robot) + " cable law";
  std::string E = fmt::format("{:g}", robot.cable.young_modulus / 1e9);
  if (!robot.cable_young_modulus.empty()) {
    E.clear();
    for (double e : robot.cable_young_modulus) E += fmt::format("{}{:g}", E.empty() ? "" : "/", e / 1e9);
  }
  return fmt::format("{} ({} cables), joint {}, E = {} GPa{}, M = {:g} kg, solver {}{}",
                     robot.name, robot.cable_count(), pulley, E,
                     options.model.elastic ? "" : " (rigid cables)", robot.platform_mass,
                     core::to_string(options.solver.kind), conventions);
}

}  // namespace cdpr::app
