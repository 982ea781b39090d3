// The tension distribution of a redundant robot (core/math/force_distribution.hpp): Pott's closed
// form on cases solved by hand, the minimum-norm fallback against an independent solution
// (one null-space direction: the feasible interval, clamped; two: a dense scan), bad input.
#include <catch2/catch.hpp>

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <limits>
#include <random>

#include "core/math/force_distribution.hpp"

using namespace cdpr;
using Catch::Matchers::Contains;

namespace {

Eigen::MatrixXd row(std::initializer_list<double> values) {
  Eigen::MatrixXd A(1, static_cast<Eigen::Index>(values.size()));
  Eigen::Index k = 0;
  for (double v : values) A(0, k++) = v;
  return A;
}

Eigen::VectorXd vec(std::initializer_list<double> values) {
  Eigen::VectorXd v(static_cast<Eigen::Index>(values.size()));
  Eigen::Index k = 0;
  for (double x : values) v[k++] = x;
  return v;
}

Eigen::MatrixXd random_matrix(std::mt19937& rng, Eigen::Index rows, Eigen::Index cols) {
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  Eigen::MatrixXd A(rows, cols);
  for (Eigen::Index k = 0; k < A.size(); ++k) A(k) = u(rng);
  return A;
}

// The minimum-norm tensions within [lower, upper] when A has one null-space direction n:
// t = t0 + lambda n, each bound an interval of lambda, the answer the interval's point
// nearest 0 (t0 is orthogonal to n). NaN when the interval is empty.
Eigen::VectorXd one_direction_answer(const Eigen::MatrixXd& A, const Eigen::VectorXd& w, double lower, double upper) {
  const Eigen::FullPivLU<Eigen::MatrixXd> lu(A);
  const Eigen::VectorXd n = lu.kernel().col(0).normalized();
  const Eigen::VectorXd t0 = A.transpose() * (A * A.transpose()).ldlt().solve(w);
  double lo = -std::numeric_limits<double>::infinity(), hi = std::numeric_limits<double>::infinity();
  for (Eigen::Index i = 0; i < n.size(); ++i) {
    const double a = (lower - t0[i]) / n[i], b = (upper - t0[i]) / n[i];
    lo = std::max(lo, std::min(a, b));
    hi = std::min(hi, std::max(a, b));
  }
  if (lo > hi) return Eigen::VectorXd::Constant(n.size(), std::numeric_limits<double>::quiet_NaN());
  return t0 + std::clamp(0.0, lo, hi) * n;
}

}  // namespace

TEST_CASE("Force distribution: Pott's closed form on two cases solved by hand", "[core][distribution]") {
  // Two cables holding 10 N along one axis, bounds [0, 100]: t = 50 + (10 - 100) / 2 each.
  const core::ForceDistribution even = core::distribute_forces(row({1.0, 1.0}), vec({10.0}), 0.0, 100.0);
  CHECK(even.method == core::DistributionMethod::kClosedForm);
  CHECK(even.tensions[0] == Approx(5.0).margin(1e-12));
  CHECK(even.tensions[1] == Approx(5.0).margin(1e-12));
  // A = [1 2], w = 290: the first solution (78, 106) exceeds 100 N on cable 2, which is then
  // fixed at 100 N and cable 1 holds the rest, 90 N.
  const core::ForceDistribution fixed = core::distribute_forces(row({1.0, 2.0}), vec({290.0}), 0.0, 100.0);
  CHECK(fixed.method == core::DistributionMethod::kClosedForm);
  CHECK(fixed.tensions[0] == Approx(90.0).margin(1e-10));
  CHECK(fixed.tensions[1] == Approx(100.0).margin(1e-10));
  CHECK(fixed.residual <= 1e-10);
  // Along [1 2] two cables of at most 100 N hold at most 300 N.
  CHECK(core::distribute_forces(row({1.0, 2.0}), vec({300.0}), 0.0, 100.0).feasible());
  CHECK_FALSE(core::distribute_forces(row({1.0, 2.0}), vec({301.0}), 0.0, 100.0).feasible());
}

TEST_CASE("Force distribution: every feasible distribution holds the wrench within the bounds", "[core][distribution]") {
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> u(-20.0, 20.0);
  int feasible = 0;
  for (int trial = 0; trial < 400; ++trial) {
    const Eigen::MatrixXd A = random_matrix(rng, 3, 5);
    const Eigen::VectorXd w = Eigen::Vector3d(u(rng), u(rng), u(rng));
    const core::ForceDistribution d = core::distribute_forces(A, w, 1.0, 30.0);
    if (!d.feasible()) continue;
    ++feasible;
    CHECK((A * d.tensions - w).norm() <= 1e-9);
    CHECK(d.tensions.minCoeff() >= 1.0 - 1e-8);
    CHECK(d.tensions.maxCoeff() <= 30.0 + 1e-8);
  }
  CHECK(feasible > 50);
}

TEST_CASE("Force distribution: the minimum-norm fallback agrees with the clamped interval of one null direction",
          "[core][distribution]") {
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> u(-10.0, 10.0);
  int compared = 0;
  for (int trial = 0; trial < 300; ++trial) {
    const Eigen::MatrixXd A = random_matrix(rng, 2, 3);
    const Eigen::VectorXd w = Eigen::Vector2d(u(rng), u(rng));
    const Eigen::VectorXd expected = one_direction_answer(A, w, 0.0, 10.0);
    const core::ForceDistribution d = core::minimum_norm_distribution(A, w, 0.0, 10.0);
    INFO("trial " << trial);
    REQUIRE(d.feasible() == expected.allFinite());
    if (!d.feasible()) continue;
    ++compared;
    CHECK((d.tensions - expected).cwiseAbs().maxCoeff() <= 1e-9);
  }
  CHECK(compared > 30);
}

TEST_CASE("Force distribution: no feasible point of a dense scan of two null directions has a smaller norm",
          "[core][distribution]") {
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> u(-10.0, 10.0);
  int scanned = 0;
  for (int trial = 0; trial < 40; ++trial) {
    const Eigen::MatrixXd A = random_matrix(rng, 2, 4);
    const Eigen::VectorXd w = Eigen::Vector2d(u(rng), u(rng));
    const core::ForceDistribution d = core::minimum_norm_distribution(A, w, 0.0, 10.0);
    const Eigen::JacobiSVD<Eigen::MatrixXd> svd(A, Eigen::ComputeThinU | Eigen::ComputeFullV);
    const Eigen::VectorXd t0 = svd.solve(w);
    const Eigen::MatrixXd N = svd.matrixV().rightCols(2);
    bool any = false;
    for (double a = -25.0; a <= 25.0; a += 0.1) {
      for (double b = -25.0; b <= 25.0; b += 0.1) {
        const Eigen::VectorXd t = t0 + N * Eigen::Vector2d(a, b);
        if (t.minCoeff() < 0.0 || t.maxCoeff() > 10.0) continue;
        any = true;
        REQUIRE(d.feasible());
        CHECK(d.tensions.norm() <= t.norm() + 1e-9);
      }
    }
    scanned += any;
  }
  CHECK(scanned > 8);
}

TEST_CASE("Force distribution: a boundary case with cable 4 at its bound is found", "[core][distribution]") {
  // Found by a random search in which the closed form alone missed it: the distributions within
  // [0, 10] N have cable 4 at 0 N.
  Eigen::MatrixXd A(3, 4);
  A << -0.2, -0.7, 0.5, -0.7, 0.7, -0.5, -0.7, 0.5, -0.3, 0.4, 0.2, 0.5;
  const Eigen::Vector3d w(3.0, -2.0, 0.0);
  const core::ForceDistribution d = core::distribute_forces(A, w, 0.0, 10.0);
  REQUIRE(d.feasible());
  CHECK((A * d.tensions - w).norm() <= 1e-9);
  CHECK((d.tensions - one_direction_answer(A, w, 0.0, 10.0)).cwiseAbs().maxCoeff() <= 1e-8);
}

TEST_CASE("Force distribution: bad input is refused with the value", "[core][distribution]") {
  CHECK_THROWS_WITH(core::distribute_forces(row({1.0, 1.0}), vec({1.0}), 5.0, 1.0), Contains("[5, 1]"));
  CHECK_THROWS_WITH(core::distribute_forces(row({1.0, 1.0}), vec({1.0}), 0.0, std::nan("")), Contains("finite"));
  CHECK_THROWS_WITH(core::distribute_forces(Eigen::MatrixXd::Ones(3, 2), vec({1.0, 1.0, 1.0}), 0.0, 1.0),
                    Contains("3 x 2"));
  CHECK_THROWS_WITH(core::distribute_forces(row({1.0, std::nan("")}), vec({1.0}), 0.0, 1.0), Contains("not finite"));
}
