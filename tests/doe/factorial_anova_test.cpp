#include "doe/factorial_anova.hpp"

#include <cmath>
#include <string>
#include <vector>

#include <boost/math/distributions/fisher_f.hpp>
#include <catch2/catch.hpp>

#include "doe/anova.hpp"
#include "doe/fractional_plan.hpp"
#include "tests/doe/tolerances.hpp"

namespace cdpr::doe {
namespace {

using test::kExact;
using test::kReference;

double boost_f_survival(double f, double df1, double df2) {
  return boost::math::cdf(
      boost::math::complement(boost::math::fisher_f_distribution<double>(df1, df2), f));
}

Eigen::MatrixXd wavy(Eigen::Index rows, Eigen::Index cols) {
  Eigen::MatrixXd y(rows, cols);
  for (Eigen::Index i = 0; i < y.size(); ++i) y(i) = std::sin(1.0 + 7.0 * static_cast<double>(i));
  return y;
}

FactorialPlan three_by_two() {
  return full_factorial({Factor::numeric("A", {1, 2, 3}), Factor::categorical("B", {"lo", "hi"})});
}

void check_adds_up(const FactorialAnova& table) {
  double ss = table.residual.sum_of_squares;
  int df = table.residual.degrees_of_freedom;
  for (const AnovaRow& row : table.terms) {
    ss += row.sum_of_squares;
    df += row.degrees_of_freedom;
  }
  CHECK(ss == Approx(table.total.sum_of_squares).margin(kExact));
  CHECK(df == table.total.degrees_of_freedom);
}

TEST_CASE("factorial ANOVA of a replicated 3 x 2 against a hand computation",
          "[doe][factorial_anova]") {
  // Cell means 10 + alpha_a + beta_b + (alpha beta)_ab with alpha = (-2, 0, 2),
  // beta = (-1, 1), (alpha beta)_a0 = -(alpha beta)_a1 = (1, -1, 0): in standard order
  // (0,0) (1,0) (2,0) (0,1) (1,1) (2,1) the means are 8, 8, 11, 8, 12, 13. The two
  // replicates are mean + d and mean - d with d = 0.5, 1, 0.5, 1, 0.5, 1.
  Eigen::MatrixXd y(6, 2);
  y << 8.5, 7.5,  //
      9.0, 7.0,   //
      11.5, 10.5,  //
      9.0, 7.0,    //
      12.5, 11.5,  //
      14.0, 12.0;
  // N = 12 observations. SS_A = 4 (4 + 0 + 4) = 32 on 2 df, SS_B = 6 (1 + 1) = 12 on 1,
  // SS_AB = 2 (1 + 1 + 0 + 1 + 1 + 0) = 8 on 2, SS_residual = 2 sum d^2 = 7.5 on 6
  // (MS 1.25), SS_total = 59.5 on 11. F = 12.8, 9.6, 3.2. F(2, 6) has the closed form
  // P(F > f) = (1 + 2 f / 6)^-3.
  const FactorialAnova table = factorial_anova(three_by_two(), y);
  REQUIRE(table.terms.size() == 3);
  const std::vector<std::string> sources{"A", "B", "A:B"};
  const std::vector<double> ss{32.0, 12.0, 8.0};
  const std::vector<int> df{2, 1, 2};
  const std::vector<double> f{12.8, 9.6, 3.2};
  for (std::size_t j = 0; j < 3; ++j) {
    const AnovaRow& row = table.terms[j];
    CHECK(row.source == sources[j]);
    CHECK(row.sum_of_squares == Approx(ss[j]).margin(kExact));
    CHECK(row.degrees_of_freedom == df[j]);
    CHECK(row.mean_square == Approx(ss[j] / df[j]).margin(kExact));
    CHECK(row.f_value == Approx(f[j]).margin(kExact));
    CHECK(row.p_value == Approx(boost_f_survival(f[j], df[j], 6)).margin(kReference));
  }
  CHECK(table.terms[0].p_value == Approx(std::pow(1.0 + 12.8 / 3.0, -3.0)).margin(kReference));
  CHECK(table.terms[2].p_value == Approx(std::pow(1.0 + 3.2 / 3.0, -3.0)).margin(kReference));
  CHECK(table.residual.source == "residual");
  CHECK(table.residual.sum_of_squares == Approx(7.5).margin(kExact));
  CHECK(table.residual.degrees_of_freedom == 6);
  CHECK(table.residual.mean_square == Approx(1.25).margin(kExact));
  CHECK(std::isnan(table.residual.f_value));
  CHECK(std::isnan(table.residual.p_value));
  CHECK(table.total.source == "total");
  CHECK(table.total.sum_of_squares == Approx(59.5).margin(kExact));
  CHECK(table.total.degrees_of_freedom == 11);
  CHECK(table.no_f_test_reason.empty());
  check_adds_up(table);
}

TEST_CASE("factorial ANOVA sums of squares add up to the total", "[doe][factorial_anova]") {
  const FactorialPlan plan = full_factorial({Factor::numeric("A", {1, 2, 3}),
                                             Factor::numeric("B", {0, 1}),
                                             Factor::categorical("C", {"x", "y"})});
  for (const Eigen::Index replicates : {1, 2, 3}) {
    INFO(replicates << " replicates");
    const FactorialAnova table = factorial_anova(plan, wavy(12, replicates));
    REQUIRE(table.terms.size() == 6);
    const std::vector<std::string> sources{"A", "B", "C", "A:B", "A:C", "B:C"};
    const std::vector<int> df{2, 1, 1, 2, 2, 1};
    for (std::size_t j = 0; j < 6; ++j) {
      CHECK(table.terms[j].source == sources[j]);
      CHECK(table.terms[j].degrees_of_freedom == df[j]);
      CHECK(table.terms[j].p_value >= 0.0);
      CHECK(table.terms[j].p_value <= 1.0);
    }
    // A:B:C (2 df) pooled with the replicate error, 12 (r - 1) df.
    CHECK(table.residual.degrees_of_freedom == 2 + 12 * (static_cast<int>(replicates) - 1));
    CHECK(table.total.degrees_of_freedom == 12 * static_cast<int>(replicates) - 1);
    check_adds_up(table);
  }
  // 4 x 3 x 2 x 2, unreplicated.
  const FactorialPlan large = full_factorial(
      {Factor::numeric("J", {1, 2, 3, 4}), Factor::numeric("h", {1, 2, 3}),
       Factor::numeric("r_p", {1, 2}), Factor::numeric("T", {1, 2})});
  const FactorialAnova table = factorial_anova(large, wavy(48, 1));
  CHECK(table.terms.size() == 10);
  CHECK(table.terms[4].source == "J:h");
  CHECK(table.terms[4].degrees_of_freedom == 6);
  CHECK(table.terms[9].source == "r_p:T");
  // 47 - (3 + 2 + 1 + 1) - (6 + 3 + 3 + 2 + 2 + 1) = 23.
  CHECK(table.residual.degrees_of_freedom == 23);
  check_adds_up(table);
}

TEST_CASE("factorial ANOVA ignores the row order of the plan", "[doe][factorial_anova]") {
  const FactorialPlan plan = full_factorial({Factor::numeric("A", {1, 2, 3}),
                                             Factor::numeric("B", {0, 1}),
                                             Factor::numeric("C", {0, 1})});
  const Eigen::MatrixXd y = wavy(12, 2);
  const FactorialPlan reversed(plan.factors(), plan.level_indices().colwise().reverse());
  const FactorialAnova a = factorial_anova(plan, y);
  const FactorialAnova b = factorial_anova(reversed, y.colwise().reverse());
  REQUIRE(a.terms.size() == b.terms.size());
  for (std::size_t j = 0; j < a.terms.size(); ++j) {
    CHECK(a.terms[j].sum_of_squares == Approx(b.terms[j].sum_of_squares).margin(kExact));
    CHECK(a.terms[j].p_value == Approx(b.terms[j].p_value).margin(kReference));
  }
  CHECK(a.residual.sum_of_squares == Approx(b.residual.sum_of_squares).margin(kExact));
}

TEST_CASE("factorial ANOVA agrees with the two-level ANOVA", "[doe][factorial_anova]") {
  // A replicated 2^2: the model is saturated in the run means, so the residual is the
  // pure error and every line agrees (the data of the doe::anova test).
  const FractionalPlan square(two_level_factors({"A", "B"}));
  Eigen::MatrixXd y(4, 2);
  y << 10, 12,  //
      20, 18,   //
      14, 16,   //
      30, 28;
  const AnovaTable two_level = anova(square, y);
  const FactorialAnova general = factorial_anova(square.plan(), y);
  REQUIRE(general.terms.size() == 3);
  for (std::size_t j = 0; j < 3; ++j) {
    const AnovaRow& expected = two_level.effects[j];
    const AnovaRow& row = general.terms[j];
    CHECK(row.source == expected.source);
    CHECK(row.sum_of_squares == Approx(expected.sum_of_squares).margin(kExact));
    CHECK(row.degrees_of_freedom == expected.degrees_of_freedom);
    CHECK(row.f_value == Approx(expected.f_value).margin(kExact));
    CHECK(row.p_value == Approx(expected.p_value).margin(kReference));
  }
  CHECK(general.residual.sum_of_squares ==
        Approx(two_level.pure_error.sum_of_squares).margin(kExact));
  CHECK(general.residual.degrees_of_freedom == two_level.pure_error.degrees_of_freedom);
  CHECK(general.total.sum_of_squares == Approx(two_level.total.sum_of_squares).margin(kExact));

  // A replicated 2^3: the same main effect and two-factor SS; A:B:C joins the residual.
  const FractionalPlan cube(two_level_factors({"A", "B", "C"}));
  const Eigen::MatrixXd z = wavy(8, 3);
  const AnovaTable cube_two_level = anova(cube, z);
  const FactorialAnova cube_general = factorial_anova(cube.plan(), z);
  double three_factor = 0.0;
  for (const AnovaRow& expected : cube_two_level.effects) {
    if (expected.source == "A:B:C") {
      three_factor = expected.sum_of_squares;
      continue;
    }
    bool found = false;
    for (const AnovaRow& row : cube_general.terms) {
      if (row.source != expected.source) continue;
      found = true;
      CHECK(row.sum_of_squares == Approx(expected.sum_of_squares).margin(kExact));
    }
    CHECK(found);
  }
  CHECK(cube_general.residual.sum_of_squares ==
        Approx(cube_two_level.pure_error.sum_of_squares + three_factor).margin(kExact));
  CHECK(cube_general.residual.degrees_of_freedom ==
        cube_two_level.pure_error.degrees_of_freedom + 1);
}

TEST_CASE("factorial ANOVA without an error to test against", "[doe][factorial_anova]") {
  // Unreplicated 3 x 2: the model uses all 5 df.
  const Eigen::VectorXd means = (Eigen::VectorXd(6) << 8, 8, 11, 8, 12, 13).finished();
  const FactorialAnova saturated = factorial_anova(three_by_two(), means);
  CHECK(saturated.residual.degrees_of_freedom == 0);
  CHECK(std::isnan(saturated.residual.mean_square));
  CHECK(saturated.terms[0].sum_of_squares == Approx(16.0).margin(kExact));
  for (const AnovaRow& row : saturated.terms) {
    CHECK(std::isnan(row.f_value));
    CHECK(std::isnan(row.p_value));
  }
  CHECK(saturated.no_f_test_reason.find("0 degrees of freedom") != std::string::npos);
  check_adds_up(saturated);

  // Identical replicates of cell means that the model fits exactly: zero mean square.
  Eigen::MatrixXd twice(6, 2);
  twice << means, means;
  const FactorialAnova exact = factorial_anova(three_by_two(), twice);
  CHECK(exact.residual.degrees_of_freedom == 6);
  CHECK(exact.residual.sum_of_squares == Approx(0.0).margin(kExact));
  CHECK(std::isnan(exact.terms[1].f_value));
  CHECK(std::isnan(exact.terms[1].p_value));
  CHECK(exact.no_f_test_reason.find("mean square is zero") != std::string::npos);
}

TEST_CASE("factorial ANOVA rejects bad input", "[doe][factorial_anova]") {
  const FractionalPlan half(two_level_factors({"A", "B", "C"}), {"C=AB"});
  REQUIRE_THROWS_WITH(factorial_anova(half.plan(), Eigen::MatrixXd::Zero(4, 2)),
                      "plan has 4 runs; a complete factorial of its factors has 8 (every level "
                      "combination exactly once)");
  Eigen::MatrixXi levels(4, 2);
  levels << 0, 0, 1, 0, 0, 0, 1, 1;
  const FactorialPlan repeated(two_level_factors({"A", "B"}), levels);
  REQUIRE_THROWS_WITH(factorial_anova(repeated, Eigen::MatrixXd::Zero(4, 2)),
                      "runs 0 and 2 have the same level combination; a complete factorial has "
                      "every combination exactly once");
  const FactorialPlan plan = three_by_two();
  REQUIRE_THROWS_WITH(factorial_anova(plan, Eigen::MatrixXd::Zero(5, 2)),
                      "response matrix has 5 rows; the plan has 6 runs");
  REQUIRE_THROWS_WITH(factorial_anova(plan, Eigen::MatrixXd::Zero(6, 0)),
                      "response matrix has no columns; at least 1 replicate is needed");
  Eigen::MatrixXd y = Eigen::MatrixXd::Zero(6, 2);
  y(3, 1) = std::nan("");
  REQUIRE_THROWS_WITH(factorial_anova(plan, y),
                      "response of run 3, replicate 1 = nan is not finite");
}

}  // namespace
}  // namespace cdpr::doe
