#pragma once
// The paper's claims, in one list, each tested on our typed results. `cdpr study paper`
// reports every one; `cdpr check` asserts those of §4-5 that our reproduction reproduces
// (a claim we do not reproduce says why, and README explains the difference).

#include <functional>
#include <string>
#include <vector>

#include "paper/doe_study.hpp"
#include "paper/optimum_study.hpp"
#include "paper/section3.hpp"
#include "paper/young_study.hpp"

namespace cdpr::paper {

/// The study whose result a claim reads.
enum class ClaimScope { kSection3, kDoe, kOptimum, kYoung };

/// The results claims are tested on; a claim whose results are missing is not evaluated.
struct PaperResults {
  const Section3Result* section3 = nullptr;
  const DoeResult* doe = nullptr;
  const OptimumResult* optimum = nullptr;
  const YoungResult* young = nullptr;
};

/// One tested statement: its name, whether it holds, and the value with its tolerance.
struct ClaimOutcome {
  std::string name;
  bool holds = false;
  std::string detail;
};

struct Claim {
  ClaimScope scope;
  std::string source;   ///< where the paper says it: "Fig. 16", "§4.2.2", ...
  std::string differs;  ///< empty when we reproduce it; else why not (not asserted by cdpr check)
  /// Outcomes (one, or one per limit, per pulley, ...); empty when not applicable.
  std::function<std::vector<ClaimOutcome>(const PaperResults&)> evaluate;
};

/// Every claim, in report order.
const std::vector<Claim>& claims();

struct TestedClaim {
  const Claim* claim;
  ClaimOutcome outcome;
  bool asserted() const { return claim->differs.empty(); }
};

/// The outcomes of the claims of `scope` whose results are present.
std::vector<TestedClaim> test_claims(const PaperResults& results, ClaimScope scope);

/// The outcomes of every claim whose results are present, in report order.
std::vector<TestedClaim> test_all_claims(const PaperResults& results);

/// Those of `claims` of `scope`, in their order.
std::vector<TestedClaim> of_scope(const std::vector<TestedClaim>& claims, ClaimScope scope);

}  // namespace cdpr::paper
