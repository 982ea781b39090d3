#include "app/model_flags.hpp"

#include <fmt/format.h>

#include <stdexcept>

#include "core/frame.hpp"
#include "core/model_names.hpp"
#include "core/robot_file.hpp"

namespace cdpr::app {

void ModelFlags::add_to(CLI::App& app, const std::vector<std::string>& hidden) {
  app.add_option("--robot", robot, "cdpr3, cdpr4 or a robot file (JSON)")->capture_default_str();
  app.add_option("--joint", joint, "pulley joint: none, sr or dr (default: the robot's)");
  app.add_option("--h", lever_arm, "pulley lever arm h, m (default 0.1)");
  app.add_option("--rp", radius, "pulley radius r_p, m (default 0.0665)");
  app.add_option("--E", young_modulus, "cable Young's modulus, Pa (default 102.2e9)");
  app.add_option("--mass", mass, "platform mass, kg (default 300)");
  app.add_option("--winch-z", winch_z,
                 "height of every winch's exit point C_i, m (default: the robot's; the workspace floor stays)");
  app.add_option("--tension-at", tension_at,
                 "where feasibility checks the tension limits: solved (the equilibrium reached) or desired (p_des)")
      ->capture_default_str();
  app.add_option("--solver", solver, "DEGM_E solver: newton or paper (the paper's scheme)")
      ->capture_default_str();
  app.add_flag("--strict,!--no-strict", strict,
               fmt::format("feasibility also requires every active tension > 0 (default here: {})", strict ? "on" : "off"));
  app.add_flag("--exact-dr", exact_dr,
               "exact universal-joint equilibrium (lever arm bisects the cable directions)");
  app.add_flag("--rigid", rigid, "rigid cables (no elasticity): the DGM_E alone");
  app.add_option("--cables", cables,
                 "best3: the paper's model, the three cables of smallest error; all: every cable in the elastic "
                 "equilibrium, slack ones at zero (MODEL.md §8)")
      ->capture_default_str();
  for (const std::string& flag : hidden) app.get_option(flag)->group("");
}

core::Robot ModelFlags::robot_model() const {
  core::Robot model = core::robot_from_spec(robot);
  if (joint) {
    model.pulley.joint = core::parse_joint(*joint);
    if (model.pulley.joint == core::Joint::kNone) {
      model.pulley.lever_arm = 0.0;
      model.pulley.radius = 0.0;
    } else if (model.pulley.radius == 0.0 && model.pulley.lever_arm == 0.0) {
      model.pulley = core::PulleyDesign{model.pulley.joint};  // a none file made sr/dr: Table 1
    }
  }
  if (lever_arm) model.pulley.lever_arm = *lever_arm;
  if (radius) model.pulley.radius = *radius;
  if (young_modulus) model.cable.young_modulus = *young_modulus;
  if (mass) model.platform_mass = *mass;
  if (winch_z) {
    if (!model.floor) model.floor = core::Frame(model).floor();
    for (core::Vec3& c : model.winches) c.z() = *winch_z;
  }
  core::validate(model);
  return model;
}

core::EvaluationOptions ModelFlags::evaluation_options() const {
  return core::evaluation_options({cables, tension_at, solver, strict, exact_dr, rigid});
}

std::string describe(const core::Robot& robot, const core::EvaluationOptions& options) {
  std::string pulley = core::to_string(robot.pulley.joint);
  if (robot.pulley.joint != core::Joint::kNone) {
    pulley += fmt::format(" h = {:g} mm, r_p = {:g} mm", robot.pulley.lever_arm * 1e3,
                          robot.pulley.radius * 1e3);
    if (core::has_exact_equilibrium(robot.pulley.joint) && options.model.exact_dr) pulley += " (exact)";
  }
  std::string conventions = options.model.strict ? ", strict" : "";
  if (options.model.cables == core::CableModel::kAll) conventions += ", every cable in the equilibrium";
  if (options.model.tension_check != core::TensionCheck::kSolvedPose) {
    conventions += ", tensions checked at the " + core::to_string(options.model.tension_check) + " pose";
  }
  if (robot.floor) conventions += fmt::format(", winches at z = {:g} m", robot.winches.front().z());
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
