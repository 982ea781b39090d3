#pragma once
// The parameter registry: every robot and model parameter a user can set, by name, in one
// table. The command-line flags (`--h 0.12`), the plan files' factors and [fixed] entries,
// the plan's [model] table and the Python setters all go through it, so that a flag and the
// plan factor of the same name cannot behave differently.
//
// Names (indices 1-based, like the cable numbers of `cdpr point`; SI units as robot files):
//   pulley.joint (none | sr | dr), pulley.lever_arm, pulley.radius,
//   cable.young_modulus (every cable), cable.young_modulus[i] (cable i), cable.diameter,
//   cable.max_tension, cable.linear_mass, cable.law_e2, cable.law_e3, cables[i].length_offset (cable i's encoder zero), platform_mass, gravity, winches.z (every winch), winches[i].z,
//   pulleys[i].x | .y | .z (its winch follows on the vertical), frame.scale (every coordinate
//   of pulleys and winches, and the floor), model.strict (on | off), model.tension_check
//   (solved | desired), model.exact_dr (on | off), model.rigid (on | off), model.cables
//   (best3 | all), model.solver (newton | paper).
// Adding a parameter is one entry in parameters.cpp (and its test).

#include <string>
#include <vector>

#include "core/model/evaluation_options.hpp"

namespace cdpr::core {

/// How an entry appears on the command line.
enum class FlagStyle {
  kNone,       ///< no flag: plan files and Python only
  kValue,      ///< `--flag VALUE`
  kSwitch,     ///< `--flag` alone sets "on"
  kNegatable,  ///< `--flag` sets "on", `--no-flag` sets "off"
};

/// One parameter (or one family of indexed parameters, such as cable.young_modulus[i]).
struct ParameterEntry {
  std::string pattern;              ///< "pulley.lever_arm", "pulleys[i].x": [i] is a 1-based cable
  std::string unit;                 ///< SI unit of a number ("m", "Pa"); "" for labels
  std::vector<std::string> labels;  ///< the labels of a categorical parameter; empty for numbers
  std::string flag;                 ///< "--h"; "" without one
  FlagStyle flag_style = FlagStyle::kNone;
  std::string help;  ///< one line for --help and the docs
  /// Sets a number or a label on the robot or the options; `cable` is the 0-based index of an
  /// indexed entry (-1 otherwise). Exactly one of the two is set.
  void (*set_number)(double value, int cable, Robot* robot, EvaluationOptions* options) = nullptr;
  void (*set_label)(const std::string& label, int cable, Robot* robot, EvaluationOptions* options) = nullptr;

  bool categorical() const { return set_label != nullptr; }
  bool indexed() const { return pattern.find("[i]") != std::string::npos; }
  /// True for the model options (model.*, orientation.*), false for the robot's parameters.
  bool option() const { return pattern.rfind("model.", 0) == 0 || pattern.rfind("orientation.", 0) == 0; }
};

/// Every entry, in the order of --help and the docs.
const std::vector<ParameterEntry>& parameter_registry();

/// A parameter resolved from its name for a robot of `cable_count` cables.
class Parameter {
 public:
  /// @throws std::invalid_argument for an unknown name (with the nearest known one) or an
  ///         index outside 1..cable_count.
  Parameter(const std::string& name, int cable_count);

  const std::string& name() const { return name_; }
  const ParameterEntry& entry() const { return *entry_; }
  bool categorical() const { return entry_->categorical(); }
  const std::vector<std::string>& labels() const { return entry_->labels; }

  /// Sets the parameter. @throws std::invalid_argument for a label it does not take, or a
  /// number for a categorical parameter (and the reverse). Limits are core::validate's.
  void apply(double value, Robot* robot, EvaluationOptions* options) const;
  void apply(const std::string& label, Robot* robot, EvaluationOptions* options) const;

  /// The number the parameter has on `robot` and `options` (core/model/parameter_values.cpp), so
  /// that apply(value(r, o)) leaves them as they were.
  /// @throws std::invalid_argument for a categorical parameter, frame.scale (a factor, not a
  ///         value), or an every-cable parameter whose cables differ (naming the per-cable one).
  double value(const Robot& robot, const EvaluationOptions& options) const;

  /// Every name pattern, for messages and docs ("cable.young_modulus[i]").
  static std::vector<std::string> patterns();

 private:
  std::string name_;
  const ParameterEntry* entry_ = nullptr;
  int cable_ = -1;  ///< 0-based cable of an indexed entry
};

/// Sets the joint as every interface does: "none" zeroes h and r_p (the fixed exit points of
/// the standard model); sr or dr on a design whose h and r_p are both 0 takes Table 1's.
void set_joint(PulleyDesign* pulley, Joint joint);

/// Moves every winch's exit point to height z, keeping the workspace floor where it was.
void set_winch_heights(Robot* robot, double z);

}  // namespace cdpr::core
