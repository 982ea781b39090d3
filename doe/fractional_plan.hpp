#pragma once

#include <cstddef>
#include <optional>
#include <string>
#include <vector>

#include "doe/effect_word.hpp"
#include "doe/factor.hpp"
#include "doe/factorial_plan.hpp"

namespace cdpr::doe {

/// Largest number of factors of a two-level plan (keeps the alias tables, 2^k words,
/// small).
inline constexpr std::size_t kMaxTwoLevelFactors = 20;

/// Words whose columns coincide up to sign in a regular fraction.
struct AliasChain {
  /// words[0] is the leader (lowest order, then lowest mask), with sign +1; every other
  /// word w, in order of (order, mask), has column(w) = w.sign * column(leader).
  std::vector<SignedWord> words;
  /// column(leader) = base_sign * the chain's column in Yates order of the base factors.
  int base_sign = 1;
};

/// A regular two-level plan 2^(k-p): a full 2^(k-p) factorial over the base factors,
/// in Yates order (first base factor fastest), plus p generated factors such as
/// "D=ABC" (column D = product of columns A, B, C). With no generators it is the full
/// 2^k plan.
///
/// Generators have the form "D=ABC", "D=-ABC" (the other half) or, for names longer
/// than one character, "r_p=J:h". Without ':' the right-hand side is split into the
/// longest factor names that match from the left. A generated factor may not appear
/// on any right-hand side.
///
/// Example:
/// @code
///   const FractionalPlan plan(two_level_factors({"A", "B", "C", "D"}), {"D=ABC"});
///   plan.defining_relation_label();  // "I = A:B:C:D"
///   plan.resolution_label();         // "IV"
/// @endcode
class FractionalPlan {
 public:
  /// @throws std::invalid_argument if there are no factors or more than
  ///         kMaxTwoLevelFactors, a factor has other than 2 levels, a name repeats, a
  ///         generator is malformed, names an unknown factor, names a generated factor on
  ///         its right-hand side, repeats a factor, or a factor has two generators.
  explicit FractionalPlan(std::vector<Factor> factors,
                          const std::vector<std::string>& generators = {});

  /// The runs in standard order (level 0 = coded -1, level 1 = coded +1).
  const FactorialPlan& plan() const { return plan_; }
  const std::vector<Factor>& factors() const { return plan_.factors(); }
  std::size_t factor_count() const { return plan_.factor_count(); }
  std::size_t run_count() const { return plan_.run_count(); }
  /// p, the number of generators.
  std::size_t generator_count() const { return generators_.size(); }
  /// Indices of the factors that are not generated, in factor order.
  const std::vector<std::size_t>& base_factors() const { return base_; }

  /// The generators as defining words, in the order given: "D=ABC" gives I = A:B:C:D.
  const std::vector<SignedWord>& generator_words() const { return generators_; }
  /// All 2^p - 1 words of the defining relation I = w1 = w2 = ..., ordered by
  /// (order, mask); empty for a full factorial.
  const std::vector<SignedWord>& defining_relation() const { return defining_; }
  /// "I = A:B:C:D" (or "I" for a full factorial).
  std::string defining_relation_label() const;
  /// Length of the shortest word of the defining relation; none for a full factorial.
  std::optional<int> resolution() const;
  /// Resolution in Roman numerals ("III", "IV", "V", ...) or "full".
  std::string resolution_label() const;

  /// The 2^(k-p) - 1 alias chains, one per estimable effect, in Yates order of the base
  /// factors: chain j - 1 is what the j-th column of Yates' algorithm estimates. Their
  /// leaders are the effects reported by yates_effects and least_squares_effects.
  const std::vector<AliasChain>& alias_chains() const { return chains_; }
  /// "A = B:C:D" or "A:B = -C:D" (a chain with one word is just its label).
  std::string alias_chain_label(const AliasChain& chain) const;
  /// Factor names of `mask` joined with ':' (see doe::effect_label).
  std::string effect_label(EffectMask mask) const;

 private:
  // Declared before plan_: the constructor fills them while it builds plan_.
  std::vector<std::size_t> base_;
  std::vector<SignedWord> generators_;
  FactorialPlan plan_;
  std::vector<SignedWord> defining_;
  std::vector<AliasChain> chains_;
};

}  // namespace cdpr::doe
