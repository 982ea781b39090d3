// Input distributions and unit-cube designs: quantiles against closed forms, moments, bounds
// checked, Latin hypercube stratification, the same points from the same seed.
#include <catch2/catch.hpp>

#include <cmath>
#include <vector>

#include "sensitivity/distribution.hpp"
#include "sensitivity/unit_designs.hpp"

using namespace cdpr::sensitivity;
using Catch::Matchers::Contains;

TEST_CASE("Distributions: quantiles and moments", "[sensitivity][distribution]") {
  const Distribution u = Distribution::uniform(67.2e9, 137.2e9);
  CHECK(u.quantile(0.0) == 67.2e9);
  CHECK(u.quantile(0.5) == Approx(102.2e9));
  CHECK(u.distribution_sd() == Approx(70e9 / std::sqrt(12.0)));
  const Distribution n = Distribution::normal(1.0, 2.0);
  CHECK(n.quantile(0.5) == Approx(1.0));
  CHECK(n.quantile(0.975) == Approx(1.0 + 2.0 * 1.959964).epsilon(1e-6));
  const Distribution t = Distribution::truncated_normal(0.0, 1.0, -1.0, 1.0);
  CHECK(t.quantile(0.0) == Approx(-1.0));
  CHECK(t.quantile(0.5) == Approx(0.0).margin(1e-12));
  CHECK(t.distribution_mean() == Approx(0.0).margin(1e-12));
  CHECK(t.distribution_sd() == Approx(0.53956).epsilon(1e-4));  // sqrt(1 - 2 phi(1) / (2 Phi(1) - 1))
  const Distribution l = Distribution::lognormal(0.0, 0.5);
  CHECK(l.quantile(0.5) == Approx(1.0));
  CHECK(l.distribution_mean() == Approx(std::exp(0.125)));
  CHECK(std::isfinite(l.quantile(0.0)));
}

TEST_CASE("Distributions: bad parameters refused with the value", "[sensitivity][distribution]") {
  CHECK_THROWS_WITH(validate(Distribution::uniform(2.0, 1.0)), Contains("low = 2 must be below high = 1"));
  CHECK_THROWS_WITH(validate(Distribution::normal(0.0, 0.0)), Contains("sd = 0 must be > 0"));
  CHECK_THROWS_WITH(validate(Distribution::lognormal(0.0, -1.0)), Contains("sigma = -1 must be > 0"));
  CHECK_THROWS_WITH(validate(Distribution::truncated_normal(0.0, 1.0, 40.0, 41.0)), Contains("probability below 1e-9"));
  CHECK_THROWS_WITH(validate(Distribution::uniform(0.0, std::nan(""))), Contains("high = nan is not finite"));
  CHECK_THROWS_WITH(parse_distribution_type("gauss"), Contains("not one of uniform, normal"));
}

TEST_CASE("Unit designs: Latin hypercube strata, seeds reproduce", "[sensitivity][distribution]") {
  const Eigen::MatrixXd u = latin_hypercube_points(50, 3, 9);
  for (int d = 0; d < 3; ++d) {
    std::vector<int> count(50, 0);
    for (Eigen::Index i = 0; i < 50; ++i) ++count[static_cast<std::size_t>(u(i, d) * 50)];
    for (int c : count) CHECK(c == 1);
  }
  CHECK(latin_hypercube_points(50, 3, 9) == u);
  CHECK(latin_hypercube_points(50, 3, 10) != u);
  const Eigen::MatrixXd m = monte_carlo_points(20000, 2, 4);
  CHECK(m.minCoeff() >= 0.0);
  CHECK(m.maxCoeff() < 1.0);
  CHECK(m.col(0).mean() == Approx(0.5).margin(0.01));
  CHECK_THROWS_WITH(monte_carlo_points(0, 2, 1), Contains("n must be at least 1"));
}
