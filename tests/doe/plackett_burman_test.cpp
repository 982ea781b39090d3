#include "doe/plackett_burman.hpp"

#include <cmath>
#include <string>
#include <vector>

#include <catch2/catch.hpp>

#include "doe/effects.hpp"
#include "doe/fractional_plan.hpp"
#include "tests/doe/tolerances.hpp"

namespace cdpr::doe {
namespace {

using test::kExact;

std::vector<std::string> names(std::size_t k) {
  std::vector<std::string> out;
  for (std::size_t i = 0; i < k; ++i) out.push_back("x" + std::to_string(i + 1));
  return out;
}

// A row of the plan as '+' and '-'.
std::string signs(const FactorialPlan& plan, Eigen::Index run) {
  std::string out;
  for (Eigen::Index f = 0; f < plan.level_indices().cols(); ++f) {
    out += plan.level_indices()(run, f) == 1 ? '+' : '-';
  }
  return out;
}

TEST_CASE("Plackett-Burman plans are balanced and orthogonal", "[doe][plackett_burman]") {
  // Plackett and Burman (1946): the first rows of the 12, 20 and 24-run plans.
  const std::vector<std::pair<std::size_t, std::string>> first_rows{
      {12, "++-+++---+-"},
      {20, "++--++++-+-+----++-"},
      {24, "+++++-+-++--++--+-+----"}};
  for (const auto& [runs, first_row] : first_rows) {
    INFO(runs << " runs");
    const FactorialPlan plan = plackett_burman(two_level_factors(names(runs - 1)));
    REQUIRE(plan.run_count() == runs);
    REQUIRE(plan.factor_count() == runs - 1);
    CHECK(signs(plan, 0) == first_row);
    // Each row is the previous one shifted one place to the right; the last is all minus.
    CHECK(signs(plan, 1) == first_row.back() + first_row.substr(0, first_row.size() - 1));
    for (Eigen::Index r = 1; r + 1 < static_cast<Eigen::Index>(runs); ++r) {
      const std::string previous = signs(plan, r - 1);
      CHECK(signs(plan, r) == previous.back() + previous.substr(0, previous.size() - 1));
    }
    CHECK(signs(plan, static_cast<Eigen::Index>(runs) - 1) == std::string(runs - 1, '-'));
    const Eigen::MatrixXd x = plan.coded();
    // Balanced: N/2 runs at each level. Orthogonal: X^T X = N I.
    CHECK(x.colwise().sum().cwiseAbs().maxCoeff() == 0.0);
    const Eigen::MatrixXd gram = x.transpose() * x;
    CHECK(gram == static_cast<double>(runs) *
                      Eigen::MatrixXd::Identity(static_cast<Eigen::Index>(runs) - 1,
                                                static_cast<Eigen::Index>(runs) - 1));
  }
}

TEST_CASE("Plackett-Burman run count is the smallest of 12, 20, 24 above the factor count",
          "[doe][plackett_burman]") {
  const std::vector<std::pair<std::size_t, std::size_t>> cases{
      {1, 12}, {7, 12}, {11, 12}, {12, 20}, {19, 20}, {20, 24}, {23, 24}};
  for (const auto& [k, runs] : cases) {
    const FactorialPlan plan = plackett_burman(two_level_factors(names(k)));
    CHECK(plan.run_count() == runs);
    // The first k columns of the full plan.
    const FactorialPlan full = plackett_burman(two_level_factors(names(runs - 1)));
    CHECK(plan.level_indices() ==
          full.level_indices().leftCols(static_cast<Eigen::Index>(k)));
  }
  // Level index 1 is '+', whatever the factor's levels.
  const FactorialPlan labelled = plackett_burman(
      {Factor::categorical("joint", {"SR", "DR"}), Factor::numeric("h", {0.0, 0.05})});
  CHECK(labelled.label(0, 0) == "DR");
  CHECK(labelled.value(0, 1) == 0.05);
  CHECK(labelled.label(11, 0) == "SR");
}

TEST_CASE("main effects recover a linear response", "[doe][plackett_burman]") {
  const FactorialPlan plan = plackett_burman(two_level_factors(names(7)));
  const Eigen::MatrixXd x = plan.coded();
  Eigen::VectorXd beta(7);
  beta << 1.5, -2.0, 0.25, 0.0, 3.0, -0.75, 0.5;
  const Eigen::VectorXd y = (10.0 + (x * beta).array()).matrix();
  const Eigen::VectorXd effects = main_effects(plan, y);
  REQUIRE(effects.size() == 7);
  for (Eigen::Index j = 0; j < 7; ++j) CHECK(effects(j) == Approx(2.0 * beta(j)).margin(kExact));

  // The main effects of a regular fraction are those of Yates' algorithm.
  const FractionalPlan fraction(two_level_factors({"A", "B", "C", "D"}), {"D=-ABC"});
  Eigen::VectorXd z(8);
  z << 3.0, 1.0, 4.0, 1.0, 5.0, 9.0, 2.0, 6.0;
  const EffectTable yates = yates_effects(fraction, z);
  const Eigen::VectorXd main = main_effects(fraction.plan(), z);
  CHECK(main(0) == Approx(yates.effects[0].value).margin(kExact));  // A
  CHECK(main(1) == Approx(yates.effects[1].value).margin(kExact));  // B
  CHECK(main(2) == Approx(yates.effects[3].value).margin(kExact));  // C
  CHECK(main(3) == Approx(yates.effects[6].value).margin(kExact));  // D

  // An unbalanced plan: runs (A, B) = (0, 0), (1, 0), (1, 1) with y = 1, 4, 10.
  // A: (4 + 10) / 2 - 1 = 6; B: 10 - (1 + 4) / 2 = 7.5.
  Eigen::MatrixXi levels(3, 2);
  levels << 0, 0, 1, 0, 1, 1;
  const FactorialPlan unbalanced(two_level_factors({"A", "B"}), levels);
  const Eigen::VectorXd u = main_effects(unbalanced, Eigen::Vector3d(1.0, 4.0, 10.0));
  CHECK(u(0) == Approx(6.0).margin(kExact));
  CHECK(u(1) == Approx(7.5).margin(kExact));
}

TEST_CASE("Plackett-Burman and main effects reject bad input", "[doe][plackett_burman]") {
  REQUIRE_THROWS_WITH(plackett_burman({}),
                      "a Plackett-Burman plan needs at least one factor, got 0");
  REQUIRE_THROWS_WITH(plackett_burman(two_level_factors(names(24))),
                      "Plackett-Burman plan has 24 factors; at most 23 are supported (24 runs)");
  REQUIRE_THROWS_WITH(
      plackett_burman({Factor::numeric("A", {1, 2}), Factor::numeric("B", {1, 2, 3})}),
      "factor 'B' has 3 levels; a two-level plan needs exactly 2");
  REQUIRE_THROWS_WITH(plackett_burman(two_level_factors({"A", "B", "A"})),
                      "factor name 'A' is used twice; names must be unique");

  const FactorialPlan plan = plackett_burman(two_level_factors(names(3)));
  REQUIRE_THROWS_WITH(main_effects(plan, Eigen::VectorXd::Zero(11)),
                      "response vector has 11 entries; the plan has 12 runs");
  Eigen::VectorXd y = Eigen::VectorXd::Zero(12);
  y(4) = std::nan("");
  REQUIRE_THROWS_WITH(main_effects(plan, y), "response of run 4 = nan is not finite");
  const FactorialPlan three = full_factorial({Factor::numeric("A", {1, 2, 3})});
  REQUIRE_THROWS_WITH(main_effects(three, Eigen::VectorXd::Zero(3)),
                      "factor 'A' has 3 levels; a two-level plan needs exactly 2");
  Eigen::MatrixXi levels(2, 2);
  levels << 0, 1, 1, 1;
  const FactorialPlan constant_b(two_level_factors({"A", "B"}), levels);
  REQUIRE_THROWS_WITH(main_effects(constant_b, Eigen::VectorXd::Zero(2)),
                      "factor 'B' never takes level index 0; its main effect is undefined");
}

}  // namespace
}  // namespace cdpr::doe
