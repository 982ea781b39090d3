#include "doe/distributions.hpp"

#include <cmath>

#include <catch2/catch.hpp>

#include "tests/doe/tolerances.hpp"

namespace cdpr::doe {
namespace {

using test::kReference;
using test::kTable;

TEST_CASE("Student-t quantiles match the table", "[doe][distributions]") {
  CHECK(student_t_quantile(0.975, 5) == Approx(2.5706).margin(kTable));
  CHECK(student_t_quantile(0.975, 2) == Approx(4.3027).margin(kTable));
  CHECK(student_t_quantile(0.95, 1) == Approx(6.3138).margin(kTable));
  CHECK(student_t_quantile(0.995, 10) == Approx(3.1693).margin(kTable));
  CHECK(student_t_quantile(0.975, 30) == Approx(2.0423).margin(kTable));
  // 30-digit references (mpmath) and symmetry.
  CHECK(student_t_quantile(0.975, 5) == Approx(2.570581835636315).margin(kReference));
  CHECK(student_t_quantile(0.025, 5) == Approx(-2.570581835636315).margin(kReference));
  CHECK(student_t_quantile(0.5, 3) == Approx(0.0).margin(kReference));
  // Cauchy (df = 1) has the closed form tan(pi (p - 1/2)).
  CHECK(student_t_quantile(0.9, 1) == Approx(std::tan(4.0 * std::atan(1.0) * 0.4)).margin(kReference));
}

TEST_CASE("Student-t CDF", "[doe][distributions]") {
  CHECK(student_t_cdf(2.570581835636315, 5) == Approx(0.975).margin(kReference));
  CHECK(student_t_cdf(1.5, 3.3) == Approx(0.888748401640354).margin(kReference));
  CHECK(student_t_cdf(-1.5, 3.3) == Approx(1.0 - 0.888748401640354).margin(kReference));
  CHECK(student_t_cdf(0.0, 7) == 0.5);
  // df = 2 has the closed form 1/2 + t / (2 sqrt(2 + t^2)).
  CHECK(student_t_cdf(1.3, 2) == Approx(0.5 + 1.3 / (2.0 * std::sqrt(2.0 + 1.69))).margin(kReference));
}

TEST_CASE("F CDF and quantiles match known values", "[doe][distributions]") {
  CHECK(f_cdf(4.9646, 1, 10) == Approx(0.95).margin(kTable));
  CHECK(f_cdf(3.4903, 3, 12) == Approx(0.95).margin(kTable));
  CHECK(f_cdf(5.8489, 2, 20) == Approx(0.99).margin(kTable));
  CHECK(f_quantile(0.95, 1, 10) == Approx(4.9646).margin(kTable));
  CHECK(f_quantile(0.95, 5, 7) == Approx(3.9715).margin(kTable));
  CHECK(f_cdf(2.5, 4, 9) == Approx(0.883285057283431).margin(kReference));
  CHECK(f_cdf(0.7, 6, 3.5) == Approx(0.328036785961535).margin(kReference));
  // F(2, d2) has the closed form 1 - (1 + 2 f / d2)^(-d2 / 2).
  CHECK(f_cdf(1.7, 2, 9) == Approx(1.0 - std::pow(1.0 + 2.0 * 1.7 / 9.0, -4.5)).margin(kReference));
  CHECK(f_survival(9.0, 1, 4) == Approx(0.039941968071719).margin(kReference));
  CHECK(f_survival(121.0, 1, 4) == Approx(0.000388171338494014).margin(1e-14));
  CHECK(f_cdf(0.0, 3, 4) == 0.0);
  // F(1, n) at t^2 equals P(|T_n| <= t).
  CHECK(f_cdf(2.25, 1, 6) == Approx(2.0 * student_t_cdf(1.5, 6) - 1.0).margin(kReference));
}

TEST_CASE("incomplete beta and the normal distribution", "[doe][distributions]") {
  CHECK(regularized_incomplete_beta(0.3, 1, 1) == Approx(0.3).margin(kReference));
  CHECK(regularized_incomplete_beta(0.3, 2.5, 1) == Approx(std::pow(0.3, 2.5)).margin(kReference));
  CHECK(regularized_incomplete_beta(0.3, 2.5, 0.5) == Approx(0.0189271240719457).margin(kReference));
  CHECK(regularized_incomplete_beta(0.6, 50, 30) == Approx(0.317057153969112).margin(kReference));
  CHECK(regularized_incomplete_beta(0.9, 50, 30) == Approx(0.99999999996157).margin(kReference));
  CHECK(normal_quantile(0.975) == Approx(1.959963984540054).margin(kReference));
  CHECK(normal_quantile(1e-10) == Approx(-6.361340902404056).margin(kReference));
  CHECK(normal_cdf(1.959963984540054) == Approx(0.975).margin(kReference));
}

TEST_CASE("distributions reject bad arguments", "[doe][distributions]") {
  REQUIRE_THROWS_WITH(student_t_quantile(1.0, 5),
                      "student_t_quantile: probability p = 1 must lie in (0, 1)");
  REQUIRE_THROWS_WITH(student_t_quantile(0.9, 0),
                      "student_t_quantile: df = 0 must be positive and finite");
  REQUIRE_THROWS_WITH(f_cdf(1.0, 2, -1), "f_cdf: df2 = -1 must be positive and finite");
  REQUIRE_THROWS_WITH(regularized_incomplete_beta(1.5, 1, 1),
                      "regularized_incomplete_beta: x = 1.5 must lie in [0, 1]");
  REQUIRE_THROWS_WITH(normal_quantile(0.0), "normal_quantile: probability p = 0 must lie in (0, 1)");
}

}  // namespace
}  // namespace cdpr::doe
