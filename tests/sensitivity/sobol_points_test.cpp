// Sobol' points: in the unit cube, and stratified like a (0, m, d)-net in every coordinate.
#include <catch2/catch.hpp>

#include <vector>

#include "sensitivity/sobol_points.hpp"

using Catch::Matchers::Contains;

TEST_CASE("Sobol points: 2^m points fill each of the 2^m intervals of every coordinate once", "[sensitivity][sobol]") {
  constexpr int kM = 8, kN = 1 << kM;
  const Eigen::MatrixXd u = cdpr::sensitivity::sobol_points(kN, 3);
  REQUIRE(u.rows() == kN);
  REQUIRE(u.cols() == 3);
  for (int d = 0; d < 3; ++d) {
    std::vector<int> count(kN, 0);
    for (int i = 0; i < kN; ++i) {
      REQUIRE(u(i, d) >= 0.0);
      REQUIRE(u(i, d) < 1.0);
      ++count[static_cast<std::size_t>(u(i, d) * kN)];
    }
    for (int c : count) CHECK(c == 1);
  }
  // The first two coordinates form a (0, m, 2)-net: one point in each of the 16 x 16 squares.
  std::vector<int> count(256, 0);
  for (int i = 0; i < kN; ++i) ++count[static_cast<std::size_t>(16 * static_cast<int>(u(i, 0) * 16) + static_cast<int>(u(i, 1) * 16))];
  for (int c : count) CHECK(c == 1);
  CHECK_THROWS_WITH(cdpr::sensitivity::sobol_points(0, 3), Contains("n must be at least 1"));
  CHECK_THROWS_WITH(cdpr::sensitivity::sobol_points(4, 0), Contains("dimension 0 is not within 1.."));
}
