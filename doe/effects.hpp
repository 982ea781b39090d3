#pragma once

#include <string>
#include <vector>

#include <Eigen/Core>

#include "doe/effect_word.hpp"
#include "doe/fractional_plan.hpp"

namespace cdpr::doe {

/// How effects are defined here; print it next to effect tables.
inline constexpr const char* kEffectDefinition =
    "effect = mean response at +1 minus mean response at -1 (coded units) "
    "= 2 x least-squares regression coefficient";

/// One estimated effect: the leader of an alias chain ("A", "A:B", ...).
struct EffectEstimate {
  std::string label;
  EffectMask mask = 0;
  double value = 0.0;
};

/// The effects of a two-level plan, one per alias chain, in the order of
/// FractionalPlan::alias_chains() (Yates order of the base factors).
struct EffectTable {
  double grand_mean = 0.0;
  std::vector<EffectEstimate> effects;

  /// The effect values as a vector, in table order.
  Eigen::VectorXd values() const;
};

/// Every main effect and interaction of every order by Yates' algorithm.
/// @param response one value per run, in standard order (see RunOrder::to_standard_order);
///        for a replicated plan pass the run means.
/// @throws std::invalid_argument if the length differs from the run count or a value is
///         not finite.
EffectTable yates_effects(const FractionalPlan& plan, const Eigen::VectorXd& response);

/// The same effects by least squares on the model matrix [1, column of each leader]:
/// effect = 2 x coefficient. Agrees with yates_effects to rounding.
/// @throws std::invalid_argument as yates_effects.
EffectTable least_squares_effects(const FractionalPlan& plan, const Eigen::VectorXd& response);

}  // namespace cdpr::doe
