#pragma once
// Command-line flags shared by every command that evaluates the model: which robot, which
// pulley, which cable, which solver. Flags override the preset or robot file.

#include <CLI/CLI.hpp>
#include <optional>
#include <string>
#include <vector>

#include "core/point_evaluation.hpp"
#include "core/robot.hpp"

namespace cdpr::app {

struct ModelFlags {
  std::string robot = "cdpr4";
  std::optional<std::string> joint;
  std::optional<double> lever_arm;
  std::optional<double> radius;
  std::optional<double> young_modulus;
  std::optional<double> mass;
  std::optional<double> winch_z;
  std::string solver = "newton";
  bool strict = false;
  std::string tension_at = "solved";
  std::string cables = "best3";
  bool exact_dr = false;
  bool rigid = false;

  /// Registers the flags on a (sub)command; those in `hidden` (set by the command itself)
  /// are left out of --help but still recognised, so that they can be refused by name.
  void add_to(CLI::App& app, const std::vector<std::string>& hidden = {});
  /// The robot with every override applied, validated. @throws std::invalid_argument.
  core::Robot robot_model() const;
  core::EvaluationOptions evaluation_options() const;
};

/// One-line description of a robot and its pulleys, for human-readable output.
std::string describe(const core::Robot& robot, const core::EvaluationOptions& options);

}  // namespace cdpr::app
