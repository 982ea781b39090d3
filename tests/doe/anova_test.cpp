#include "doe/anova.hpp"

#include <cmath>

#include <catch2/catch.hpp>

#include "tests/doe/tolerances.hpp"

namespace cdpr::doe {
namespace {

using test::kExact;
using test::kReference;

TEST_CASE("ANOVA of a replicated 2^2 against a hand computation", "[doe][anova]") {
  const FractionalPlan plan(two_level_factors({"A", "B"}));
  // Standard order (1), a, b, ab; two replicates each.
  Eigen::MatrixXd y(4, 2);
  y << 10, 12,  //
      20, 18,   //
      14, 16,   //
      30, 28;
  // Run means 11, 19, 15, 29; grand mean 18.5.
  // A = (19 + 29)/2 - (11 + 15)/2 = 11, B = (15 + 29)/2 - (11 + 19)/2 = 7,
  // AB = (11 + 29)/2 - (19 + 15)/2 = 3.  SS = N effect^2 / 4 with N = 8:
  // SS_A = 242, SS_B = 98, SS_AB = 18.  Pure error: every pair is mean +- 1, so
  // SS_E = 8 on 4 df, MS_E = 2; F = 121, 49, 9.  SS_T = 366 = 242 + 98 + 18 + 8 on 7 df.
  // p = P(F(1,4) > F) = P(|T_4| > sqrt(F)) = I_x(2, 1/2), x = 4 / (4 + F); integrating
  // gives p = 1 - 1.5 s + 0.5 s^3 with s = sqrt(F / (F + 4)).
  const AnovaTable table = anova(plan, y);
  REQUIRE(table.effects.size() == 3);
  const std::vector<std::string> sources{"A", "B", "A:B"};
  const std::vector<double> ss{242.0, 98.0, 18.0};
  for (std::size_t j = 0; j < 3; ++j) {
    const AnovaRow& row = table.effects[j];
    CHECK(row.source == sources[j]);
    CHECK(row.sum_of_squares == Approx(ss[j]).margin(kExact));
    CHECK(row.degrees_of_freedom == 1);
    CHECK(row.mean_square == Approx(ss[j]).margin(kExact));
    CHECK(row.f_value == Approx(ss[j] / 2.0).margin(kExact));
    const double s = std::sqrt(row.f_value / (row.f_value + 4.0));
    CHECK(row.p_value == Approx(1.0 - 1.5 * s + 0.5 * s * s * s).margin(kReference));
  }
  CHECK(table.effects[2].p_value == Approx(0.039941968071719).margin(kReference));
  CHECK(table.pure_error.sum_of_squares == Approx(8.0).margin(kExact));
  CHECK(table.pure_error.degrees_of_freedom == 4);
  CHECK(table.pure_error.mean_square == Approx(2.0).margin(kExact));
  CHECK(std::isnan(table.pure_error.f_value));
  CHECK(table.total.sum_of_squares == Approx(366.0).margin(kExact));
  CHECK(table.total.degrees_of_freedom == 7);
}

TEST_CASE("ANOVA sums of squares add up to the total", "[doe][anova]") {
  const FractionalPlan plan(two_level_factors({"A", "B", "C", "D"}), {"D=-ABC"});
  Eigen::MatrixXd y(8, 3);
  for (Eigen::Index i = 0; i < y.size(); ++i) y(i) = std::sin(1.0 + 7.0 * static_cast<double>(i));
  const AnovaTable table = anova(plan, y);
  double sum = table.pure_error.sum_of_squares;
  int df = table.pure_error.degrees_of_freedom;
  for (const AnovaRow& row : table.effects) {
    sum += row.sum_of_squares;
    df += row.degrees_of_freedom;
  }
  CHECK(sum == Approx(table.total.sum_of_squares).margin(kExact));
  CHECK(df == table.total.degrees_of_freedom);
  CHECK(table.pure_error.degrees_of_freedom == 16);
}

TEST_CASE("ANOVA rejects bad input", "[doe][anova]") {
  const FractionalPlan plan(two_level_factors({"A", "B"}));
  REQUIRE_THROWS_WITH(anova(plan, Eigen::MatrixXd::Zero(3, 2)),
                      "response matrix has 3 rows; the plan has 4 runs");
  REQUIRE_THROWS_WITH(anova(plan, Eigen::MatrixXd::Zero(4, 1)),
                      "ANOVA with pure error needs at least 2 replicates per run, got 1");
}

}  // namespace
}  // namespace cdpr::doe
