#pragma once

#include <cstddef>
#include <vector>

#include <Eigen/Core>

#include "doe/factor.hpp"
#include "doe/factorial_plan.hpp"

namespace cdpr::doe {

/// Largest number of factors of a Plackett-Burman plan (the 24-run plan has 23 columns).
inline constexpr std::size_t kMaxPlackettBurmanFactors = 23;

/// Plackett-Burman screening plan (Plackett and Burman 1946) for k two-level factors:
/// N runs, N the smallest of 12, 20, 24 with N > k, and the first k of its N - 1 columns.
/// Every column has N/2 runs at each level and every two columns are orthogonal, so the
/// k main effects are estimated independently (each is partially aliased with many
/// two-factor interactions: use it for screening).
///
/// Cyclic construction from the first rows of Plackett and Burman:
///   N = 12: + + - + + + - - - + -
///   N = 20: + + - - + + + + - + - + - - - - + + -
///   N = 24: + + + + + - + - + + - - + + - - + - + - - - -
/// row r + 1 (r = 0 .. N - 3) is row r shifted cyclically one place to the right (its
/// last sign moves to the front), so entry j of row r is sign (j - r) mod (N - 1) of the
/// first row; the last row is all minus. Level index 1 is +, level index 0 is -
/// (level 1 of each factor, coded +1, is its "+" level). Rows are in that order.
/// @throws std::invalid_argument if there are no factors or more than
///         kMaxPlackettBurmanFactors, a factor has other than 2 levels, or a name repeats.
FactorialPlan plackett_burman(std::vector<Factor> factors);

/// Main effect of every factor of a two-level plan: mean response over the runs at
/// level index 1 minus mean over the runs at level index 0 (coded +1 minus coded -1, as
/// kEffectDefinition). Works for any two-level plan, balanced or not; in an orthogonal
/// plan (full or regular fractional factorial, Plackett-Burman) these are the
/// least-squares main effects.
/// @param response one value per run, in the plan's row order.
/// @return one effect per factor, in factor order.
/// @throws std::invalid_argument if a factor has other than 2 levels or never takes one
///         of them, the length differs from the run count, or a value is not finite.
Eigen::VectorXd main_effects(const FactorialPlan& plan, const Eigen::VectorXd& response);

}  // namespace cdpr::doe
