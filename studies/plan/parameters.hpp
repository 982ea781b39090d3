#pragma once
// The robot and model parameters a plan's factor may set, by name:
//   pulley.joint (none | sr | dr), pulley.lever_arm, pulley.radius,
//   cable.young_modulus (every cable), cable.young_modulus[i] (cable i), cable.diameter,
//   cable.max_tension, platform_mass, gravity,
//   winches.z (every winch), winches[i].z, pulleys[i].x | .y | .z (its winch follows on the
//   vertical), frame.scale (every coordinate of pulleys and winches, and the floor),
//   model.strict (on | off), model.tension_check (solved | desired), model.exact_dr (on | off).
// Indices are 1-based, like the cable numbers of `cdpr point`. Lengths in m, E in Pa,
// masses in kg: SI, as the robot files.

#include <string>
#include <vector>

#include "core/point_evaluation.hpp"

namespace cdpr::studies {

class Parameter {
 public:
  /// @throws std::invalid_argument for an unknown name (with the nearest known one) or an
  ///         index outside 1..cable_count.
  Parameter(const std::string& name, int cable_count);

  const std::string& name() const { return name_; }
  /// True for a parameter set by labels (joint, tension check, on/off switches).
  bool categorical() const;
  /// The labels a categorical parameter takes.
  std::vector<std::string> labels() const;

  /// Sets the parameter. @throws std::invalid_argument for a label it does not take, or a
  /// number for a categorical parameter (and the reverse). Limits are core::validate's.
  void apply(double value, core::Robot* robot, core::EvaluationOptions* options) const;
  void apply(const std::string& label, core::Robot* robot, core::EvaluationOptions* options) const;

  /// Every name pattern, for messages and docs ("cable.young_modulus[i]").
  static std::vector<std::string> patterns();

 private:
  enum class Target {
    kJoint, kLeverArm, kRadius, kYoungModulus, kCableYoungModulus, kDiameter, kMaxTension, kMass, kGravity,
    kWinchesZ, kWinchZ, kPulleyCoordinate, kFrameScale, kStrict, kTensionCheck, kExactDr,
  };
  std::string name_;
  Target target_ = Target::kLeverArm;
  int index_ = -1;  ///< 0-based cable
  int axis_ = -1;   ///< 0, 1, 2 for x, y, z
};

}  // namespace cdpr::studies
