// Morris screening: exact elementary effects of a linear function, and the ranking of a
// function whose inputs matter in a known order.
#include <catch2/catch.hpp>

#include <cmath>

#include "sensitivity/morris.hpp"

using namespace cdpr::sensitivity;
using Catch::Matchers::Contains;

TEST_CASE("Morris: a linear function's effects are its coefficients, sigma zero", "[sensitivity][morris]") {
  const MorrisDesign design = morris_design(4, 20, 4, 3);
  REQUIRE(design.points.rows() == 20 * 5);
  CHECK(design.delta == Approx(2.0 / 3.0));
  CHECK(design.points.minCoeff() >= 0.0);
  CHECK(design.points.maxCoeff() <= 1.0 + 1e-12);
  const double a[4] = {10.0, -5.0, 1.0, 0.0};
  Eigen::VectorXd y(design.points.rows());
  for (Eigen::Index r = 0; r < y.size(); ++r) {
    y[r] = 0.0;
    for (int i = 0; i < 4; ++i) y[r] += a[i] * design.points(r, i);
  }
  const std::vector<MorrisIndex> m = morris_indices(design, y);
  for (int i = 0; i < 4; ++i) {
    CHECK(m[i].mu == Approx(a[i]).margin(1e-9));
    CHECK(m[i].mu_star == Approx(std::abs(a[i])).margin(1e-9));
    CHECK(m[i].sigma == Approx(0.0).margin(1e-9));
  }
}

TEST_CASE("Morris: mu* ranks the inputs of a nonlinear function, sigma flags the interaction", "[sensitivity][morris]") {
  // y = 8 x1^2 + 4 x2 + 2 x3 x4 + 0.1 x5: ranking x1 > x2 > x3 = x4 > x5; only x1, x3, x4 have sigma > 0.
  const MorrisDesign design = morris_design(5, 50, 4, 11);
  Eigen::VectorXd y(design.points.rows());
  for (Eigen::Index r = 0; r < y.size(); ++r) {
    const auto x = design.points.row(r);
    y[r] = 8 * x[0] * x[0] + 4 * x[1] + 2 * x[2] * x[3] + 0.1 * x[4];
  }
  const std::vector<MorrisIndex> m = morris_indices(design, y);
  CHECK(m[0].mu_star > m[1].mu_star);
  CHECK(m[1].mu_star > m[2].mu_star);
  CHECK(m[1].mu_star > m[3].mu_star);
  CHECK(m[2].mu_star > m[4].mu_star);
  CHECK(m[3].mu_star > m[4].mu_star);
  CHECK(m[1].sigma == Approx(0.0).margin(1e-9));
  CHECK(m[4].sigma == Approx(0.0).margin(1e-9));
  CHECK(m[0].sigma > 0.1);
  CHECK(m[2].sigma > 0.1);
}

TEST_CASE("Morris: bad input refused", "[sensitivity][morris]") {
  CHECK_THROWS_WITH(morris_design(3, 1, 4, 1), Contains("trajectories = 1 must be at least 2"));
  CHECK_THROWS_WITH(morris_design(3, 10, 5, 1), Contains("levels = 5 must be even"));
  const MorrisDesign design = morris_design(2, 4, 4, 1);
  CHECK_THROWS_WITH(morris_indices(design, Eigen::VectorXd::Zero(5)), Contains("design rows"));
}
