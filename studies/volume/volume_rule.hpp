#pragma once
// How a volume study finds which cells lie in V_L(lim): every cell solved (counting), or
// cells solved only where the error crosses a limit or the feasibility boundary (adaptive).

#include <string>

#include "core/support/enum_names.hpp"

namespace cdpr::studies {

enum class VolumeRule {
  kAdaptive,  ///< blocks of cells whose corners agree are filled from their corners (studies/volume/adaptive_field.hpp)
  kCount,     ///< every cell's centre solved (the paper's §3.3.3)
};

inline constexpr auto kVolumeRuleNames =
    core::enum_names(std::pair{VolumeRule::kAdaptive, "adaptive"}, std::pair{VolumeRule::kCount, "count"});
static_assert(kVolumeRuleNames.complete(), "name every VolumeRule in kVolumeRuleNames");

/// "adaptive", "count".
inline std::string to_string(VolumeRule rule) { return kVolumeRuleNames.name(rule); }
/// @throws std::invalid_argument for another name, naming the choices.
inline VolumeRule parse_volume_rule(const std::string& text) {
  return core::parse_enum(kVolumeRuleNames, text, "volume rule");
}

}  // namespace cdpr::studies
