#include "doe/minimum_aberration.hpp"

#include <algorithm>
#include <bitset>
#include <optional>
#include <string>
#include <vector>

#include <catch2/catch.hpp>

#include "doe/fractional_plan.hpp"

namespace cdpr::doe {
namespace {

std::vector<std::string> letters(std::size_t k) {
  std::vector<std::string> names;
  for (std::size_t i = 0; i < k; ++i) names.emplace_back(1, static_cast<char>('A' + i));
  return names;
}

FractionalPlan make_plan(const std::vector<std::string>& names,
                         const std::vector<std::string>& generators) {
  return FractionalPlan(two_level_factors(names), generators);
}

// Word length pattern (A3, A4, ..., Ak) of the defining relation.
std::vector<int> word_length_pattern(const FractionalPlan& plan) {
  std::vector<int> pattern(plan.factor_count() - 2, 0);
  for (const SignedWord& word : plan.defining_relation()) {
    ++pattern[static_cast<std::size_t>(effect_order(word.mask)) - 3];
  }
  return pattern;
}

struct Candidate {
  std::vector<std::string> generators;
  int resolution = 0;  // length of the shortest word; k + 1 for the full factorial
  std::vector<int> pattern;
};

// Every regular 2^(k-p) plan with base factors the first m = k - p letters, in the
// documented tie-break order: columns (sets of at least two base factors) by size, then
// by mask; plans as increasing lists of columns, in lexicographic order.
std::vector<Candidate> all_plans(std::size_t k, std::size_t m) {
  const auto names = letters(k);
  std::vector<unsigned> columns;
  for (unsigned c = 1; c < (1U << m); ++c) {
    if (std::bitset<8>(c).count() >= 2) columns.push_back(c);
  }
  std::stable_sort(columns.begin(), columns.end(), [](unsigned a, unsigned b) {
    return std::bitset<8>(a).count() < std::bitset<8>(b).count();
  });
  const std::size_t p = k - m;
  std::vector<Candidate> plans;
  if (p > columns.size()) return plans;
  std::vector<std::size_t> pick(p);
  for (std::size_t i = 0; i < p; ++i) pick[i] = i;
  while (true) {
    Candidate candidate;
    for (std::size_t j = 0; j < p; ++j) {
      std::string text = names[m + j] + "=";
      for (std::size_t b = 0; b < m; ++b) {
        if ((columns[pick[j]] >> b) & 1U) text += names[b];
      }
      candidate.generators.push_back(text);
    }
    const FractionalPlan plan = make_plan(names, candidate.generators);
    candidate.resolution = plan.resolution().value_or(static_cast<int>(k) + 1);
    candidate.pattern = word_length_pattern(plan);
    plans.push_back(candidate);
    // Next combination in lexicographic order.
    std::size_t i = p;
    while (i > 0 && pick[i - 1] == columns.size() - p + (i - 1)) --i;
    if (i == 0) break;
    ++pick[i - 1];
    for (std::size_t j = i; j < p; ++j) pick[j] = pick[j - 1] + 1;
  }
  return plans;
}

TEST_CASE("minimum aberration plans from the catalogues", "[doe][minimum_aberration]") {
  // Chen, Sun and Wu (1993); Wu and Hamada (2009), tables 5A: runs and word length
  // pattern (A3, A4, ...) of the minimum aberration 2^(k-p) plan.
  struct Known {
    std::size_t k;
    int resolution;
    std::size_t runs;
    std::vector<int> pattern;
  };
  const std::vector<Known> known{
      {5, 3, 8, {2, 1, 0}},                       // 2^(5-2) III: D=AB, E=AC
      {7, 3, 8, {7, 7, 0, 0, 1}},                 // 2^(7-4) III, saturated
      {9, 3, 16, {4, 14, 8, 0, 4, 1, 0}},         // 2^(9-5) III
      {5, 5, 16, {0, 0, 1}},                      // 2^(5-1) V: E=ABCD
      {6, 4, 16, {0, 3, 0, 0}},                   // 2^(6-2) IV
      {7, 4, 16, {0, 7, 0, 0, 0}},                // 2^(7-3) IV
      {8, 4, 16, {0, 14, 0, 0, 0, 1}},            // 2^(8-4) IV
      {9, 4, 32, {0, 6, 8, 0, 0, 1, 0}},          // 2^(9-4) IV
      {6, 5, 32, {0, 0, 0, 1}},                   // 2^(6-1) VI
      {7, 5, 64, {0, 0, 0, 0, 1}},                // 2^(7-1) VII: 32 runs reach only IV
      {8, 5, 64, {0, 0, 2, 1, 0, 0}},             // 2^(8-2) V
      {10, 5, 128, {0, 0, 3, 3, 1, 0, 0, 0}},     // 2^(10-3) V
  };
  for (const Known& plan : known) {
    const auto names = letters(plan.k);
    const FractionalPlan fraction =
        make_plan(names, minimum_aberration_generators(names, plan.resolution));
    INFO(plan.k << " factors, resolution " << plan.resolution);
    CHECK(fraction.run_count() == plan.runs);
    CHECK(fraction.resolution().value_or(0) >= plan.resolution);
    CHECK(word_length_pattern(fraction) == plan.pattern);
  }
}

TEST_CASE("minimum aberration generators follow the documented tie-break",
          "[doe][minimum_aberration]") {
  CHECK(minimum_aberration_generators(letters(5), 5) == std::vector<std::string>{"E=ABCD"});
  CHECK(minimum_aberration_generators(letters(5), 4) == std::vector<std::string>{"E=ABCD"});
  CHECK(minimum_aberration_generators(letters(6), 4) ==
        std::vector<std::string>{"E=ABC", "F=ABD"});
  CHECK(minimum_aberration_generators(letters(7), 4) ==
        std::vector<std::string>{"E=ABC", "F=ABD", "G=ACD"});
  CHECK(minimum_aberration_generators(letters(5), 3) ==
        std::vector<std::string>{"D=AB", "E=AC"});
  CHECK(minimum_aberration_generators(letters(3), 3) == std::vector<std::string>{"C=AB"});
  // The textbook choice E=ABC, F=BCD has the same word length pattern.
  const auto six = minimum_aberration_generators(letters(6), 4);
  CHECK(word_length_pattern(make_plan(letters(6), {"E=ABC", "F=BCD"})) ==
        word_length_pattern(make_plan(letters(6), six)));
}

TEST_CASE("minimum aberration agrees with a brute force over every regular plan",
          "[doe][minimum_aberration]") {
  for (std::size_t k = 3; k <= 8; ++k) {
    // All plans with fewer runs than the full factorial, by base factor count m.
    std::vector<std::vector<Candidate>> plans(k);
    for (std::size_t m = 2; m < k; ++m) plans[m] = all_plans(k, m);
    for (int resolution = 3; resolution <= static_cast<int>(k) + 1; ++resolution) {
      INFO(k << " factors, resolution " << resolution);
      // Brute force: the smallest m with a plan that reaches the resolution, then the first
      // plan of smallest word length pattern in the tie-break order.
      std::optional<Candidate> expected;
      std::size_t expected_runs = std::size_t{1} << k;
      for (std::size_t m = 2; m < k && !expected; ++m) {
        for (const Candidate& candidate : plans[m]) {
          if (candidate.resolution < resolution) continue;
          if (!expected || candidate.pattern < expected->pattern) expected = candidate;
        }
        if (expected) expected_runs = std::size_t{1} << m;
      }
      const auto generators = minimum_aberration_generators(letters(k), resolution);
      const FractionalPlan plan = make_plan(letters(k), generators);
      CHECK(plan.run_count() == expected_runs);
      CHECK(plan.resolution().value_or(static_cast<int>(k) + 1) >= resolution);
      if (expected) {
        CHECK(generators == expected->generators);
        CHECK(word_length_pattern(plan) == expected->pattern);
      } else {
        CHECK(generators.empty());  // only the full factorial reaches it
      }
    }
  }
}

TEST_CASE("minimum aberration with long names, many factors, and no fraction",
          "[doe][minimum_aberration]") {
  const std::vector<std::string> names{"J", "h", "r_p", "T", "w"};
  const auto generators = minimum_aberration_generators(names, 5);
  CHECK(generators == std::vector<std::string>{"w=J:h:r_p:T"});
  CHECK(make_plan(names, generators).resolution() == 5);

  CHECK(minimum_aberration_generators(letters(2), 3).empty());
  CHECK(minimum_aberration_generators(letters(4), 5).empty());
  CHECK(minimum_aberration_generators(letters(6), 40).empty());

  // 15 factors: resolution IV in 32 runs (at most 2^(m-1) factors for IV), resolution V
  // in 256 runs (at most 11 factors in 128 runs).
  const auto fifteen = letters(15);
  const FractionalPlan four = make_plan(fifteen, minimum_aberration_generators(fifteen, 4));
  CHECK(four.run_count() == 32);
  CHECK(four.resolution() == 4);
  const FractionalPlan five = make_plan(fifteen, minimum_aberration_generators(fifteen, 5));
  CHECK(five.run_count() == 256);
  CHECK(five.resolution().value_or(0) >= 5);
  const auto eleven = letters(11);
  CHECK(make_plan(eleven, minimum_aberration_generators(eleven, 5)).run_count() == 128);
}

TEST_CASE("minimum aberration rejects bad input", "[doe][minimum_aberration]") {
  REQUIRE_THROWS_WITH(minimum_aberration_generators(letters(4), 2),
                      "minimum aberration plan: resolution 2 must be at least 3");
  REQUIRE_THROWS_WITH(minimum_aberration_generators(letters(1), 3),
                      "minimum aberration plan needs at least 2 factors, got 1");
  REQUIRE_THROWS_WITH(minimum_aberration_generators(letters(16), 3),
                      "minimum aberration plan has 16 factors; at most 15 are supported");
  REQUIRE_THROWS_WITH(minimum_aberration_generators({"A", "B", "A"}, 3),
                      "factor name 'A' is used twice; names must be unique");
  REQUIRE_THROWS_WITH(minimum_aberration_generators({"A", "B", "C=D"}, 3),
                      "factor name 'C=D' must be non-empty and contain no whitespace or any of "
                      "':=+-'");
}

}  // namespace
}  // namespace cdpr::doe
