#pragma once
// What a plan expects of its results (a plan file's [[expect]] tables, or built in C++),
// checked after the runs: the sign, size, ordering and significance of effects, bounds on
// the responses and on Sobol' indices, and which runs are best. Every expectation carries
// an explicit tolerance in the unit of what it checks. A user's CI asserts them through
// `cdpr run` (exit 3 when one fails, --junit FILE).

#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "core/support/enum_names.hpp"

namespace cdpr::studies {

enum class ExpectationKind {
  kEffectSign,      ///< effect = "J:r_p", sign = "-": the effect < -tolerance ("+": > tolerance)
  kLargestEffect,   ///< largest = "J:r_p": its |effect| beats every other's by tolerance
  kEffectOrder,     ///< order = ["J:r_p", "h:r_p", ...]: each |effect| beats the next's by tolerance
  kEffectBounds,    ///< effect = "h", min/max (on |effect| / |ratio_to| with ratio_to), widened by tolerance
  kSignificance,    ///< effect = "r_p", significant = "lenth_me" | "lenth_sme" | "anova"
  kResponseBounds,  ///< statistic = "each" | "mean" | "min" | "max", min/max, widened by tolerance
  kSobolBounds,     ///< sobol = "E", index = "S" | "ST", min/max (interval = true: its interval inside)
  kBestRuns,        ///< best_runs = "lowest" | "highest", at = [{factor = level, ...}, ...]
  kOptimum,         ///< optimum_at = {r_p = [lo, hi], ...}: a response surface's fitted optimum there, min/max on its value
};
inline constexpr auto kExpectationKindNames = core::enum_names(
    std::pair{ExpectationKind::kEffectSign, "effect sign"}, std::pair{ExpectationKind::kLargestEffect, "largest effect"},
    std::pair{ExpectationKind::kEffectOrder, "effect order"}, std::pair{ExpectationKind::kEffectBounds, "effect bounds"},
    std::pair{ExpectationKind::kSignificance, "significance"}, std::pair{ExpectationKind::kResponseBounds, "response bounds"},
    std::pair{ExpectationKind::kSobolBounds, "Sobol' bounds"}, std::pair{ExpectationKind::kBestRuns, "best runs"}, std::pair{ExpectationKind::kOptimum, "optimum"});
static_assert(kExpectationKindNames.complete(), "name every ExpectationKind");
inline std::string to_string(ExpectationKind kind) { return kExpectationKindNames.name(kind); }

enum class RunStatistic { kEach, kMean, kMin, kMax };
inline constexpr auto kRunStatisticNames =
    core::enum_names(std::pair{RunStatistic::kEach, "each"}, std::pair{RunStatistic::kMean, "mean"},
                     std::pair{RunStatistic::kMin, "min"}, std::pair{RunStatistic::kMax, "max"});
static_assert(kRunStatisticNames.complete(), "name every RunStatistic");
inline std::string to_string(RunStatistic statistic) { return kRunStatisticNames.name(statistic); }

enum class SignificanceTest { kLenthMe, kLenthSme, kAnova };
inline constexpr auto kSignificanceTestNames =
    core::enum_names(std::pair{SignificanceTest::kLenthMe, "lenth_me"}, std::pair{SignificanceTest::kLenthSme, "lenth_sme"},
                     std::pair{SignificanceTest::kAnova, "anova"});
static_assert(kSignificanceTestNames.complete(), "name every SignificanceTest");
inline std::string to_string(SignificanceTest test) { return kSignificanceTestNames.name(test); }

/// A run named by some of its factors' levels ({"J": "dr", "h": "0.1"}), levels as written
/// (labels, or numbers compared as numbers).
using RunLevels = std::vector<std::pair<std::string, std::string>>;

struct PlanExpectation {
  ExpectationKind kind = ExpectationKind::kEffectSign;
  std::string where;     ///< "plan.toml:31:1" (empty when built in C++), for messages
  std::string response;  ///< the response value checked; empty: the plan's only one
  double tolerance = 0.0;  ///< explicit, >= 0, in the unit of what is checked
  std::string effect;    ///< sign, bounds, significance, largest: "J:r_p" (factor names, any order)
  std::vector<std::string> order;  ///< kEffectOrder
  int sign = 0;          ///< kEffectSign: -1 or +1
  std::optional<double> min, max;  ///< bounds (at least one)
  std::string ratio_to;  ///< kEffectBounds: bound |effect| / |ratio_to| instead of the effect
  RunStatistic statistic = RunStatistic::kEach;
  SignificanceTest test = SignificanceTest::kLenthMe;
  double alpha = 0.05;   ///< kSignificance with anova: p < alpha
  std::string factor;    ///< kSobolBounds
  bool total = false;    ///< kSobolBounds: ST instead of S
  bool interval = false;  ///< kSobolBounds: the whole interval within the bounds
  bool lowest = true;    ///< kBestRuns: lowest or highest responses
  std::vector<RunLevels> at;  ///< kBestRuns: the runs expected best (any order)
  RunLevels among;       ///< kBestRuns: only the runs at these levels compete
  /// kOptimum: the range of each factor (natural units) the fitted optimum must lie in.
  std::vector<std::pair<std::string, std::pair<double, double>>> optimum_at;
};

/// The outcome of one expectation: what it checks, whether it holds, the measured value and
/// the tolerance, in words.
struct ExpectationOutcome {
  std::string check;   ///< "effect J:r_p is negative"
  bool holds = false;
  double value = 0.0;  ///< the measured value (NaN where there is none)
  double tolerance = 0.0;
  std::string detail;  ///< "J:r_p = -0.1476; must be < -0 (tolerance 0)"
  std::string where;
};

/// Whether every outcome holds.
bool all_hold(const std::vector<ExpectationOutcome>& outcomes);

}  // namespace cdpr::studies
