#pragma once
// How the controller computes the commanded unstretched lengths from the standard model
// (MODEL.md §11): the paper's standard lengths, or lengths pretensioned by planned tensions.

#include <string>

#include "core/support/enum_names.hpp"

namespace cdpr::core {

enum class Controller {
  kStandard,      ///< L0_i = L_TS,i(p_des, R_des): the paper's (§4, §9); gravity keeps the cables taut
  kPretensioned,  ///< L0_i = L_TS,i / (1 + ε_i(t*_i)), t* planned at the desired pose (fully constrained robots)
};

inline constexpr auto kControllerNames =
    enum_names(std::pair{Controller::kStandard, "standard"}, std::pair{Controller::kPretensioned, "pretensioned"});
static_assert(kControllerNames.complete(), "name every Controller in kControllerNames");

/// "standard", "pretensioned".
inline std::string to_string(Controller controller) { return kControllerNames.name(controller); }
/// @throws std::invalid_argument for another name, naming the choices.
inline Controller parse_controller(const std::string& text) { return parse_enum(kControllerNames, text, "--controller"); }

}  // namespace cdpr::core
