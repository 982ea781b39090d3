#pragma once
// Which cables hold the platform: the paper's three of smallest error (MODEL.md §5) or every
// cable in the elastic equilibrium (§8).

#include <string>

namespace cdpr::core {

enum class CableModel {
  kBest3,  ///< the paper's: every candidate three-cable set solved, the feasible one of smallest error kept
  kAll,    ///< every cable, elastic, slack ones at zero (core/all_cable_equilibrium.hpp)
};

/// "best3", "all".
std::string to_string(CableModel model);
/// @throws std::invalid_argument for another name, naming the choices.
CableModel parse_cable_model(const std::string& text);

}  // namespace cdpr::core
