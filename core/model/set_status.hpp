#pragma once
// The status of an equilibrium, whichever model solved it (MODEL.md §6, §8-9).

#include <string>

#include "core/support/enum_names.hpp"

namespace cdpr::core {

/// Outcome of one equilibrium (a three-cable set, every cable, a rigid platform). Only
/// kConverged is feasible.
enum class SetStatus {
  kConverged,     ///< solved on the low branch, geometry valid, tensions within limits
  kNotConverged,  ///< the solver did not reach the residual tolerance
  kInaccessible,  ///< a tangent construction fails, or the solution is not below the pulleys
  kOverTension,   ///< an active tension exceeds T_a
  kSlack,         ///< strict mode: an active tension is <= 0 (rigid platforms: or below the minimum tension)
  kUnstable,      ///< rigid platforms: the equilibrium's stiffness is not positive definite
  kNoTensions,    ///< the pretensioned controller found no tensions within the limits at p_des (MODEL.md §11)
};

inline constexpr auto kSetStatusNames =
    enum_names(std::pair{SetStatus::kConverged, "converged"}, std::pair{SetStatus::kNotConverged, "not_converged"},
               std::pair{SetStatus::kInaccessible, "inaccessible"}, std::pair{SetStatus::kOverTension, "over_tension"},
               std::pair{SetStatus::kSlack, "slack"}, std::pair{SetStatus::kUnstable, "unstable"},
               std::pair{SetStatus::kNoTensions, "no_tensions"});
static_assert(kSetStatusNames.complete(), "name every SetStatus in kSetStatusNames");

/// "converged", "not_converged", "inaccessible", "over_tension", "slack", "unstable", "no_tensions".
inline std::string to_string(SetStatus status) { return kSetStatusNames.name(status); }

}  // namespace cdpr::core
