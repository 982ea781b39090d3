#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "doe/factor.hpp"

namespace cdpr::doe {

/// A word (main effect or interaction) as a bit set over a plan's factors: bit i set
/// means factor i takes part. 0 is the identity I. Mask order is Yates order
/// (A, B, AB, C, AC, BC, ABC, ...).
using EffectMask = std::uint64_t;

/// A word with a sign, as in "I = -ABD" or "A = -BD".
struct SignedWord {
  EffectMask mask = 0;
  int sign = 1;  ///< +1 or -1
};

/// Number of factors in the word (1 for a main effect, 2 for a two-factor interaction).
int effect_order(EffectMask mask);

/// Label of the word: factor names joined with ':' in factor order ("J", "J:h",
/// "J:h:r_p"); "I" for the identity.
/// @throws std::invalid_argument if the mask names a factor beyond `factors`.
std::string effect_label(EffectMask mask, const std::vector<Factor>& factors);

/// As effect_label, prefixed with '-' for a negative sign.
std::string effect_label(const SignedWord& word, const std::vector<Factor>& factors);

}  // namespace cdpr::doe
