#include "doe/fractional_plan.hpp"

#include <catch2/catch.hpp>

namespace cdpr::doe {
namespace {

std::vector<std::string> chain_labels(const FractionalPlan& plan) {
  std::vector<std::string> labels;
  for (const AliasChain& chain : plan.alias_chains()) labels.push_back(plan.alias_chain_label(chain));
  return labels;
}

TEST_CASE("2^(4-1) with D = ABC: I = ABCD, resolution IV, A aliased with BCD",
          "[doe][fractional_plan]") {
  const FractionalPlan plan(two_level_factors({"A", "B", "C", "D"}), {"D=ABC"});
  REQUIRE(plan.run_count() == 8);
  REQUIRE(plan.generator_count() == 1);
  CHECK(plan.base_factors() == std::vector<std::size_t>{0, 1, 2});
  const Eigen::MatrixXd x = plan.plan().coded();
  for (Eigen::Index r = 0; r < 8; ++r) {
    CHECK(x(r, 0) == ((r & 1) ? 1.0 : -1.0));  // base factors in Yates order
    CHECK(x(r, 3) == x(r, 0) * x(r, 1) * x(r, 2));
  }
  REQUIRE(plan.defining_relation().size() == 1);
  CHECK(plan.defining_relation()[0].mask == 0b1111);
  CHECK(plan.defining_relation()[0].sign == 1);
  CHECK(plan.defining_relation_label() == "I = A:B:C:D");
  CHECK(plan.resolution() == 4);
  CHECK(plan.resolution_label() == "IV");
  CHECK(chain_labels(plan) == std::vector<std::string>{"A = B:C:D", "B = A:C:D", "A:B = C:D",
                                                       "C = A:B:D", "A:C = B:D", "B:C = A:D",
                                                       "D = A:B:C"});
}

TEST_CASE("the other half fraction D = -ABC flips the signs", "[doe][fractional_plan]") {
  const FractionalPlan plan(two_level_factors({"A", "B", "C", "D"}), {"D = -ABC"});
  const Eigen::MatrixXd x = plan.plan().coded();
  for (Eigen::Index r = 0; r < 8; ++r) CHECK(x(r, 3) == -x(r, 0) * x(r, 1) * x(r, 2));
  CHECK(plan.defining_relation_label() == "I = -A:B:C:D");
  CHECK(plan.alias_chain_label(plan.alias_chains()[0]) == "A = -B:C:D");
  CHECK(plan.alias_chain_label(plan.alias_chains()[6]) == "D = -A:B:C");
  CHECK(plan.alias_chains()[6].base_sign == -1);  // column D = -column ABC
  CHECK(plan.alias_chains()[0].base_sign == 1);
}

TEST_CASE("2^(5-2) with D = AB, E = AC: resolution III", "[doe][fractional_plan]") {
  const FractionalPlan plan(two_level_factors({"A", "B", "C", "D", "E"}), {"D=AB", "E=AC"});
  REQUIRE(plan.run_count() == 8);
  // Generators ABD, ACE and their product BCDE.
  CHECK(plan.defining_relation_label() == "I = A:B:D = A:C:E = B:C:D:E");
  CHECK(plan.resolution() == 3);
  CHECK(plan.resolution_label() == "III");
  // Each chain is a base column times {I, ABD, ACE, BCDE}; leader = shortest word.
  CHECK(chain_labels(plan) ==
        std::vector<std::string>{"A = B:D = C:E = A:B:C:D:E", "B = A:D = C:D:E = A:B:C:E",
                                 "D = A:B = B:C:E = A:C:D:E", "C = A:E = B:D:E = A:B:C:D",
                                 "E = A:C = B:C:D = A:B:D:E", "B:C = D:E = A:C:D = A:B:E",
                                 "C:D = B:E = A:B:C = A:D:E"});
  // Every word of the 2^5 appears in exactly one chain or in the defining relation.
  std::vector<int> seen(32, 0);
  seen[0] = 1;
  for (const SignedWord& w : plan.defining_relation()) ++seen[w.mask];
  for (const AliasChain& chain : plan.alias_chains()) {
    for (const SignedWord& w : chain.words) ++seen[w.mask];
  }
  CHECK(seen == std::vector<int>(32, 1));
}

TEST_CASE("full factorial has no defining relation", "[doe][fractional_plan]") {
  const FractionalPlan plan(two_level_factors({"A", "B", "C"}));
  CHECK(plan.run_count() == 8);
  CHECK(plan.defining_relation().empty());
  CHECK(plan.defining_relation_label() == "I");
  CHECK_FALSE(plan.resolution().has_value());
  CHECK(plan.resolution_label() == "full");
  REQUIRE(plan.alias_chains().size() == 7);
  CHECK(plan.alias_chain_label(plan.alias_chains()[6]) == "A:B:C");
}

TEST_CASE("generators with multi-character names", "[doe][fractional_plan]") {
  const auto factors = two_level_factors({"J", "h", "r_p", "T"});
  const FractionalPlan with_colons(factors, {"T=J:h:r_p"});
  const FractionalPlan run_together(factors, {"T=Jhr_p"});
  CHECK(with_colons.defining_relation_label() == "I = J:h:r_p:T");
  CHECK(run_together.defining_relation_label() == "I = J:h:r_p:T");
  CHECK(with_colons.plan().level_indices() == run_together.plan().level_indices());
  CHECK(with_colons.effect_label(0b0101) == "J:r_p");
}

TEST_CASE("2^(7-4) resolution III and 2^(6-1) resolution VI", "[doe][fractional_plan]") {
  const FractionalPlan saturated(two_level_factors({"A", "B", "C", "D", "E", "F", "G"}),
                                 {"D=AB", "E=AC", "F=BC", "G=ABC"});
  CHECK(saturated.run_count() == 8);
  CHECK(saturated.defining_relation().size() == 15);
  CHECK(saturated.resolution_label() == "III");
  const FractionalPlan half(two_level_factors({"A", "B", "C", "D", "E", "F"}), {"F=ABCDE"});
  CHECK(half.resolution() == 6);
  CHECK(half.resolution_label() == "VI");
}

TEST_CASE("bad two-level plans are rejected", "[doe][fractional_plan]") {
  const auto abcd = two_level_factors({"A", "B", "C", "D"});
  REQUIRE_THROWS_WITH(FractionalPlan(std::vector<Factor>{}), "a plan needs at least one factor, got 0");
  REQUIRE_THROWS_WITH(FractionalPlan(abcd, {"D=ABX"}),
                      "generator 'D=ABX' names unknown factor 'X'");
  REQUIRE_THROWS_WITH(FractionalPlan(abcd, {"E=ABC"}),
                      "generator 'E=ABC' names unknown factor 'E'");
  REQUIRE_THROWS_WITH(FractionalPlan(abcd, {"DABC"}),
                      "generator 'DABC' must have the form 'D=ABC' or 'D=-ABC'");
  REQUIRE_THROWS_WITH(FractionalPlan(abcd, {"D=-"}),
                      "generator 'D=-' must have the form 'D=ABC' or 'D=-ABC'");
  REQUIRE_THROWS_WITH(FractionalPlan(abcd, {"D=ABC", "C=AB"}),
                      "generator 'D=ABC' uses generated factor 'C' on its right-hand side");
  REQUIRE_THROWS_WITH(FractionalPlan(abcd, {"D=AB", "D=AC"}),
                      "factor 'D' has more than one generator");
  REQUIRE_THROWS_WITH(FractionalPlan(abcd, {"D=ABA"}), "generator 'D=ABA' repeats factor 'A'");
  REQUIRE_THROWS_WITH(
      FractionalPlan({Factor::numeric("A", {1, 2}), Factor::numeric("B", {1, 2, 3})}),
      "factor 'B' has 3 levels; a two-level plan needs exactly 2");
  REQUIRE_THROWS_WITH(FractionalPlan(two_level_factors({"A", "A"})),
                      "factor name 'A' is used twice; names must be unique");
}

}  // namespace
}  // namespace cdpr::doe
