#pragma once
// Command-line flags shared by every command that evaluates the model: which robot, and each
// entry of the parameter registry (core/model/parameters.hpp) that has a flag (--joint, --h, --E,
// --strict, --cables, ...). Flags override the preset or robot file, through the registry.

#include <CLI/CLI.hpp>
#include <deque>
#include <optional>
#include <string>
#include <vector>

#include "core/equilibrium/equilibrium_model.hpp"
#include "core/model/parameters.hpp"
#include "core/three_cable/point_evaluation.hpp"
#include "core/robot/robot.hpp"

namespace cdpr::app {

struct ModelFlags {
  /// The value a registry entry's flag was given, if any.
  struct Given {
    const core::ParameterEntry* entry = nullptr;
    std::optional<double> number;
    std::optional<std::string> label;
  };

  std::string robot = "cdpr4";
  /// The model options before the flags: the command's own conventions (a study's defaults).
  core::ModelOptions defaults;
  std::deque<Given> given;  ///< one per flagged registry entry (a deque: CLI11 keeps pointers into it)
  /// --rpy ROLL,PITCH,YAW in degrees: orientation.roll, .pitch and .yaw of the registry, in rad.
  std::optional<std::string> rpy;

  /// Registers the flags on a (sub)command; those in `hidden` (set by the command itself)
  /// are left out of --help but still recognised, so that they can be refused by name.
  void add_to(CLI::App& app, const std::vector<std::string>& hidden = {});
  /// The robot with every given robot flag applied, validated. @throws std::invalid_argument.
  core::Robot robot_model() const;
  /// `defaults` with every given model flag applied.
  core::EvaluationOptions evaluation_options() const;
  /// The model of robot_model() under evaluation_options(): its kind, and every combination
  /// it does not have refused by name before any work. @throws std::invalid_argument.
  core::EquilibriumModel equilibrium_model() const;
};

/// "a preset (cdpr3, cdpr4, cogiro) or a robot file (JSON)": the --robot help, from the presets.
std::string robot_choices();

/// One-line description of a robot and its pulleys, for human-readable output.
std::string describe(const core::Robot& robot, const core::EvaluationOptions& options);

}  // namespace cdpr::app
