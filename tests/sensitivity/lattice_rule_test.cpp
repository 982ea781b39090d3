// Rank-1 lattice rules: the points, the embedded half-lattice, the worst-case error against
// its closed form and against the rule's own error on the space's representer, and the CBC
// search's vector against the tensor-product rule of the same size.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <numeric>
#include <set>

#include <tbb/global_control.h>

#include "sensitivity/lattice_rule.hpp"

using namespace cdpr;
using sensitivity::RankOneLattice;

namespace {

constexpr double kLatticeTestPi = 3.14159265358979323846;
// CoGiRo's RW_C, 14.25 x 9.86 x 3.31 m: the index's weights (length / longest)^2.
const std::vector<double> kCogiroWeights{1.0, 0.48, 0.054};

double bernoulli2(double x) { return x * x - x + 1.0 / 6.0; }

// The rule on every `stride`-th point (stride 2: the half lattice) applied to f.
template <typename F>
double rule(const RankOneLattice& lattice, F f, std::int64_t stride = 1) {
  double sum = 0.0;
  for (std::int64_t k = 0; k < lattice.points; k += stride) sum += f(lattice.point(k));
  return sum / static_cast<double>(lattice.points / stride);
}

// The weighted Korobov space's representer prod_j (1 + gamma_j 2 pi^2 B2(u_j)): its integral
// is 1 and a lattice rule's error on it is P.
double representer(const Eigen::VectorXd& u) {
  double f = 1.0;
  for (Eigen::Index j = 0; j < u.size(); ++j) {
    f *= 1.0 + kCogiroWeights[static_cast<std::size_t>(j)] * 2.0 * kLatticeTestPi * kLatticeTestPi * bernoulli2(u[j]);
  }
  return f;
}

}  // namespace

TEST_CASE("Lattice rule: every axis takes N distinct values k / N, and the even points are the half lattice",
          "[sensitivity][lattice]") {
  const RankOneLattice lattice = sensitivity::embedded_lattice(4912, kCogiroWeights);
  REQUIRE(lattice.generator.size() == 3);
  CHECK(lattice.generator[0] == 1);  // the heaviest axis
  CHECK(lattice.point(0).isZero());
  for (std::size_t j = 0; j < 3; ++j) {
    std::set<std::int64_t> values;
    for (std::int64_t k = 0; k < lattice.points; ++k) values.insert(std::llround(lattice.point(k)[static_cast<Eigen::Index>(j)] * 4912.0));
    CHECK(values.size() == 4912);
  }
  RankOneLattice half{2456, {}};
  for (std::int64_t z : lattice.generator) half.generator.push_back(z % 2456);
  for (std::int64_t k = 0; k < 2456; ++k) REQUIRE(lattice.point(2 * k) == half.point(k));
}

TEST_CASE("Lattice rule: the worst-case error has its closed form and is the error on the space's representer",
          "[sensitivity][lattice]") {
  // One dimension, z = 1: (1/N) sum_k B2(k/N) = B2(0) / N^2, so P = gamma pi^2 / (3 N^2).
  const RankOneLattice line{100, {1}};
  CHECK(sensitivity::squared_worst_case_error(line, {0.7}, 100) == Approx(0.7 * kLatticeTestPi * kLatticeTestPi / 3e4).epsilon(1e-10));
  // The rule's error on the representer, on every point and on the even ones.
  const RankOneLattice lattice = sensitivity::embedded_lattice(1000, kCogiroWeights);
  CHECK(rule(lattice, representer) - 1.0 == Approx(sensitivity::squared_worst_case_error(lattice, kCogiroWeights, 1000)).epsilon(1e-9));
  CHECK(rule(lattice, representer, 2) - 1.0 == Approx(sensitivity::squared_worst_case_error(lattice, kCogiroWeights, 500)).epsilon(1e-9));
}

TEST_CASE("Lattice rule: the searched vector integrates low frequencies exactly and beats the tensor rule of its size",
          "[sensitivity][lattice]") {
  // 4912 points: every candidate (1224) tried; 20000: 2048 of its 4000, by the golden ratio.
  for (std::int64_t n : {std::int64_t{4912}, std::int64_t{20000}}) {
    const RankOneLattice lattice = sensitivity::embedded_lattice(n, kCogiroWeights);
    INFO("N = " << n << ", z = " << lattice.generator[0] << ", " << lattice.generator[1] << ", " << lattice.generator[2]);
    // exp(2 pi i h.u) for every h in [-2, 2]^3 but 0: its integral, 0, exactly (to round-off)
    for (int a = -2; a <= 2; ++a) {
      for (int b = -2; b <= 2; ++b) {
        for (int c = -2; c <= 2; ++c) {
          if (a == 0 && b == 0 && c == 0) continue;
          const double mean = rule(lattice, [&](const Eigen::VectorXd& u) { return std::cos(2.0 * kLatticeTestPi * (a * u[0] + b * u[1] + c * u[2])); });
          REQUIRE(std::abs(mean) < 1e-10);
        }
      }
    }
    // The tensor rectangle rule of n^(1/3) points per axis: prod_j (1 + gamma_j pi^2 / (3 m^2)) - 1.
    const double m = std::cbrt(static_cast<double>(n));
    double tensor = 1.0;
    for (double gamma : kCogiroWeights) tensor *= 1.0 + gamma * kLatticeTestPi * kLatticeTestPi / (3.0 * m * m);
    tensor -= 1.0;
    const double p = sensitivity::squared_worst_case_error(lattice, kCogiroWeights, n);
    const double half = sensitivity::squared_worst_case_error(lattice, kCogiroWeights, n / 2);
    INFO("P(N) " << p << ", P(N/2) " << half << ", tensor " << tensor);
    CHECK(p < tensor / 100.0);
    CHECK(half < tensor / 20.0);
  }
}

TEST_CASE("Lattice rule: the search gives the same vector for any thread count", "[sensitivity][lattice]") {
  // 15624 points: more candidates than are tried, so the golden-ratio pick is exercised too.
  for (std::int64_t n : {std::int64_t{2196}, std::int64_t{15624}}) {
    RankOneLattice one, two;
    {
      const tbb::global_control limit(tbb::global_control::max_allowed_parallelism, 1);
      one = sensitivity::embedded_lattice(n, {0.2, 1.0, 0.6});
    }
    {
      const tbb::global_control limit(tbb::global_control::max_allowed_parallelism, 2);
      two = sensitivity::embedded_lattice(n, {0.2, 1.0, 0.6});
    }
    CHECK(one.generator == two.generator);
  }
  const RankOneLattice a = sensitivity::embedded_lattice(2196, {0.2, 1.0, 0.6});
  CHECK(a.generator[1] == 1);  // the heaviest axis, wherever it is
}

TEST_CASE("Lattice rule: bad input is rejected, naming the value", "[sensitivity][lattice]") {
  using Catch::Matchers::Contains;
  CHECK_THROWS_WITH(sensitivity::embedded_lattice(4913, kCogiroWeights), Contains("4913") && Contains("even"));
  CHECK_THROWS_WITH(sensitivity::embedded_lattice(2, kCogiroWeights), Contains("from 4"));
  CHECK_THROWS_WITH(sensitivity::embedded_lattice(std::int64_t{1} << 32, kCogiroWeights), Contains("2147483648"));
  CHECK_THROWS_WITH(sensitivity::embedded_lattice(100, {}), Contains("no weights"));
  CHECK_THROWS_WITH(sensitivity::embedded_lattice(100, {1.0, 0.0, 0.5}), Contains("weight 1"));
  CHECK_THROWS_WITH(sensitivity::embedded_lattice(100, {1.0, std::nan(""), 0.5}), Contains("weight 1"));
  const RankOneLattice lattice = sensitivity::embedded_lattice(100, kCogiroWeights);
  CHECK_THROWS_WITH(sensitivity::squared_worst_case_error(lattice, kCogiroWeights, 30), Contains("do not divide"));
  CHECK_THROWS_WITH(sensitivity::squared_worst_case_error(lattice, {1.0}, 100), Contains("1 weights for 3"));
}

TEST_CASE("Lattice rule: the boustrophedon order takes every point once, each next to the one before",
          "[sensitivity][lattice]") {
  const RankOneLattice lattice = sensitivity::embedded_lattice(4912, kCogiroWeights);  // K = 8's 17^3 - 1
  const std::vector<std::int64_t> order = sensitivity::boustrophedon_order(lattice);
  REQUIRE(order.size() == 4911);
  CHECK(std::set<std::int64_t>(order.begin(), order.end()).size() == order.size());
  CHECK(*std::min_element(order.begin(), order.end()) == 1);
  CHECK(*std::max_element(order.begin(), order.end()) == 4911);
  // Consecutive points are about a cell (1/17) apart; in the lattice's own order they are about
  // a third of the cube apart. The distance is periodic-free: in the cube itself.
  const auto mean_step = [&](const std::vector<std::int64_t>& ks) {
    double sum = 0.0;
    for (std::size_t i = 1; i < ks.size(); ++i) sum += (lattice.point(ks[i]) - lattice.point(ks[i - 1])).norm();
    return sum / static_cast<double>(ks.size() - 1);
  };
  std::vector<std::int64_t> natural(4911);
  std::iota(natural.begin(), natural.end(), 1);
  INFO("mean step: boustrophedon " << mean_step(order) << ", natural " << mean_step(natural));
  CHECK(mean_step(order) < 2.0 / 17.0);
  CHECK(mean_step(natural) > 0.3);
  // Each row runs along the first axis, turning back: within a row the first coordinate is monotone.
  std::size_t turns = 0;
  for (std::size_t i = 2; i < order.size(); ++i) {
    const double a = lattice.point(order[i - 2])[0], b = lattice.point(order[i - 1])[0], c = lattice.point(order[i])[0];
    turns += (b - a) * (c - b) < 0.0;
  }
  CHECK(turns < order.size() / 4);  // a turn per row of about one point per cell, 17 per row
}
