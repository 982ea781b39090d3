#pragma once

#include <cstddef>
#include <string>
#include <vector>

namespace cdpr::doe {

/// Largest number of factors minimum_aberration_generators searches over.
inline constexpr std::size_t kMaxMinimumAberrationFactors = 15;

/// Generators of the minimum aberration regular two-level plan: among the 2^(k-p) plans
/// of the k = factor_names.size() factors with the fewest runs whose resolution is at
/// least `resolution`, the one whose word length pattern (A3, A4, ..., Ak; A_i = number
/// of words of length i in the defining relation) is lexicographically smallest
/// (Fries and Hunter 1980).
///
/// The base factors are the first k - p names, the generated factors the last p; the
/// generators are in the syntax FractionalPlan accepts, all with a + sign, one per
/// generated factor in factor order: "E=ABC" when every name is a single character,
/// "r_p=J:h:T" otherwise. The result is empty when the full factorial is the only plan
/// that reaches the resolution, i.e. when resolution > k.
///
/// The search is exhaustive over the regular plans with base factors fixed (pruned by
/// the word length pattern and by swaps of two base factors, neither of which can
/// drop the answer), so the result is certain, not heuristic.
///
/// Tie-break (many plans share the minimum word length pattern): a generated column is a
/// set of base factors, ordered first by size, then by its bit mask with the first base
/// factor as the lowest bit (AB < AC < BC < AD < ... < ABC < ABD < ...); a plan is the
/// increasing list of its p columns, the i-th assigned to the i-th generated factor; the
/// plan returned is the first of the minimum aberration plans in lexicographic order of
/// these lists. Example: 6 factors, resolution IV gives {"E=ABC", "F=ABD"}.
///
/// @code
///   minimum_aberration_generators({"A", "B", "C", "D", "E"}, 5);  // {"E=ABCD"}
///   const auto names = std::vector<std::string>{"A", "B", "C", "D", "E", "F", "G"};
///   FractionalPlan plan(two_level_factors(names), minimum_aberration_generators(names, 4));
///   plan.run_count();  // 16, word length pattern (0, 7, 0, 0, 0)
/// @endcode
/// @throws std::invalid_argument if resolution < 3, there are fewer than 2 or more than
///         kMaxMinimumAberrationFactors names, or a name is one FractionalPlan rejects
///         (empty, with whitespace or any of ":=+-", or repeated).
std::vector<std::string> minimum_aberration_generators(const std::vector<std::string>& factor_names,
                                                       int resolution);

}  // namespace cdpr::doe
