#pragma once
// The model choices of a run (MODEL.md §3, §5-6, §8; docs/sag.md): which cables hold the
// platform, their shape, where tension limits are checked, and the options of ModelOptions.

#include <string>

#include "core/math/rotation.hpp"
#include "core/model/controller.hpp"
#include "core/robot/robot.hpp"
#include "core/support/enum_names.hpp"

namespace cdpr::core {

enum class CableModel {
  kBest3,  ///< the paper's: every candidate three-cable set solved, the feasible one of smallest error kept
  kAll,    ///< every cable, elastic, slack ones at zero (core/every_cable/every_cable_equilibrium.hpp)
};

inline constexpr auto kCableModelNames = enum_names(std::pair{CableModel::kBest3, "best3"}, std::pair{CableModel::kAll, "all"});
static_assert(kCableModelNames.complete(), "name every CableModel in kCableModelNames");

/// "best3", "all".
inline std::string to_string(CableModel model) { return kCableModelNames.name(model); }
/// @throws std::invalid_argument for another name, naming the choices.
inline CableModel parse_cable_model(const std::string& text) { return parse_enum(kCableModelNames, text, "--cables"); }

/// How a cable hangs between its sheave and the platform: straight (the paper's, MODEL.md §2)
/// or an elastic catenary under its own weight (docs/sag.md; cable.linear_mass).
enum class CableShape {
  kStraight,
  kCatenary,
};

inline constexpr auto kCableShapeNames =
    enum_names(std::pair{CableShape::kStraight, "straight"}, std::pair{CableShape::kCatenary, "catenary"});
static_assert(kCableShapeNames.complete(), "name every CableShape in kCableShapeNames");

/// "straight", "catenary".
inline std::string to_string(CableShape shape) { return kCableShapeNames.name(shape); }
/// @throws std::invalid_argument for another name, naming the choices.
inline CableShape parse_cable_shape(const std::string& text) { return parse_enum(kCableShapeNames, text, "--cable-model"); }

/// Where the tension limits of feasibility are checked (MODEL.md §6 checks them at the solved
/// pose; the paper does not say, and the desired pose is what a workspace computed from the
/// commanded poses would use).
enum class TensionCheck {
  kSolvedPose,   ///< the tensions of the equilibrium DEGM_E reaches (MODEL.md §6)
  kDesiredPose,  ///< the tensions the extended statics give at p_des (eqs. 11-12 at p_des)
};

inline constexpr auto kTensionCheckNames =
    enum_names(std::pair{TensionCheck::kSolvedPose, "solved"}, std::pair{TensionCheck::kDesiredPose, "desired"});
static_assert(kTensionCheckNames.complete(), "name every TensionCheck in kTensionCheckNames");

/// "solved" or "desired".
inline std::string to_string(TensionCheck check) { return kTensionCheckNames.name(check); }
/// @throws std::invalid_argument for another name.
inline TensionCheck parse_tension_check(const std::string& text) {
  return parse_enum(kTensionCheckNames, text, "tension check");
}

/// Model choices of a run (MODEL.md §3, §6).
struct ModelOptions {
  bool exact_dr = false;  ///< exact universal-joint equilibrium instead of the paper's bisector
  bool strict = false;    ///< feasibility also requires every active tension > 0
  bool elastic = true;    ///< false: rigid cables (the DGM_E of the paper)
  TensionCheck tension_check = TensionCheck::kSolvedPose;
  /// best3 or all: read by the study engine (evaluate_points) and `cdpr point`; evaluate_point
  /// itself is always the paper's best-three model.
  CableModel cables = CableModel::kBest3;
  /// Rigid platforms: feasibility also requires every tension >= this, N (0: none).
  double min_tension = 0.0;
  /// Rigid platforms: the desired orientation of every pose, (roll, pitch, yaw), rad.
  Vec3 orientation = Vec3::Zero();
  /// Straight cables (the paper's) or catenaries under the cable's weight (docs/sag.md).
  CableShape cable_shape = CableShape::kStraight;
  /// How the commanded lengths come from the standard model (MODEL.md §11).
  Controller controller = Controller::kStandard;
};

/// The equilibrium holds every cable (a rigid platform, or --cables all): no three-cable set
/// is chosen.
inline bool every_cable_equilibrium(const Robot& robot, const ModelOptions& model) {
  return robot.rigid_platform() || model.cables == CableModel::kAll;
}

/// The desired orientation of every pose: model.orientation for a rigid platform, I for a
/// point mass.
inline Mat3 desired_rotation(const Robot& robot, const ModelOptions& model) {
  return robot.rigid_platform() ? rotation_from_rpy(model.orientation) : Mat3::Identity();
}

}  // namespace cdpr::core
