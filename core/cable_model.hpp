#pragma once
// Which cables hold the platform: the paper's three of smallest error (MODEL.md §5) or every
// cable in the elastic equilibrium (§8).

#include <string>

#include "core/enum_names.hpp"

namespace cdpr::core {

enum class CableModel {
  kBest3,  ///< the paper's: every candidate three-cable set solved, the feasible one of smallest error kept
  kAll,    ///< every cable, elastic, slack ones at zero (core/all_cable_equilibrium.hpp)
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

}  // namespace cdpr::core
