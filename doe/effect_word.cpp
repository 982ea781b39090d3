#include "doe/effect_word.hpp"

#include <bitset>
#include <stdexcept>

namespace cdpr::doe {

int effect_order(EffectMask mask) {
  return static_cast<int>(std::bitset<64>(mask).count());
}

std::string effect_label(EffectMask mask, const std::vector<Factor>& factors) {
  if (factors.size() < 64 && (mask >> factors.size()) != 0) {
    throw std::invalid_argument("effect mask " + std::to_string(mask) +
                                " names a factor beyond the " +
                                std::to_string(factors.size()) + " factors of the plan");
  }
  if (mask == 0) return "I";
  std::string label;
  for (std::size_t i = 0; i < factors.size(); ++i) {
    if ((mask >> i) & 1U) {
      if (!label.empty()) label += ':';
      label += factors[i].name();
    }
  }
  return label;
}

std::string effect_label(const SignedWord& word, const std::vector<Factor>& factors) {
  return (word.sign < 0 ? "-" : "") + effect_label(word.mask, factors);
}

}  // namespace cdpr::doe
