// Sobol' indices on functions whose indices are known in closed form: Ishigami and the
// Sobol' G-function; every true value inside its bootstrap interval (widened by half its
// width: a 95 % interval misses 1 time in 20) and the intervals shrinking with N.
#include <catch2/catch.hpp>

#include <cmath>

#include "sensitivity/distribution.hpp"
#include "sensitivity/sobol_indices.hpp"

using namespace cdpr::sensitivity;
using Catch::Matchers::Contains;

namespace {

constexpr double kPi = 3.14159265358979323846;

Eigen::VectorXd evaluate(const Eigen::MatrixXd& u, double (*f)(const Eigen::RowVectorXd&)) {
  Eigen::VectorXd y(u.rows());
  for (Eigen::Index i = 0; i < u.rows(); ++i) y[i] = f(u.row(i));
  return y;
}

double ishigami(const Eigen::RowVectorXd& u) {
  const Distribution x = Distribution::uniform(-kPi, kPi);
  const double x1 = x.quantile(u[0]), x2 = x.quantile(u[1]), x3 = x.quantile(u[2]);
  return std::sin(x1) + 7.0 * std::pow(std::sin(x2), 2) + 0.1 * std::pow(x3, 4) * std::sin(x1);
}

const double kG[8] = {0, 1, 4.5, 9, 99, 99, 99, 99};

double g_function(const Eigen::RowVectorXd& u) {
  double y = 1.0;
  for (int i = 0; i < 8; ++i) y *= (std::abs(4.0 * u[i] - 2.0) + kG[i]) / (1.0 + kG[i]);
  return y;
}

void check_within(double truth, double estimate, double low, double high, const char* what) {
  const double margin = 0.5 * (high - low);
  INFO(what << ": true " << truth << ", estimate " << estimate << " in [" << low << ", " << high << "]");
  CHECK(low <= estimate);
  CHECK(estimate <= high);
  CHECK(truth >= low - margin);
  CHECK(truth <= high + margin);
}

}  // namespace

TEST_CASE("Sobol indices: Ishigami (a = 7, b = 0.1)", "[sensitivity][sobol]") {
  const SaltelliDesign design = saltelli_design(8192, 3);
  CHECK(design.points().rows() == 8192 * 5);
  const SobolResult r = sobol_indices(design, evaluate(design.points(), ishigami));
  const double S[3] = {0.3139, 0.4424, 0.0}, ST[3] = {0.5576, 0.4424, 0.2437};
  for (int i = 0; i < 3; ++i) {
    check_within(S[i], r.indices[i].S, r.indices[i].S_low, r.indices[i].S_high, "S");
    check_within(ST[i], r.indices[i].ST, r.indices[i].ST_low, r.indices[i].ST_high, "ST");
    CHECK(std::abs(r.indices[i].S - S[i]) < 0.02);
    CHECK(std::abs(r.indices[i].ST - ST[i]) < 0.02);
  }
  // Variance of Ishigami: a^2/8 + b pi^4/5 + b^2 pi^8/18 + 1/2.
  const double variance = 49.0 / 8 + 0.1 * std::pow(kPi, 4) / 5 + 0.01 * std::pow(kPi, 8) / 18 + 0.5;
  CHECK(r.variance == Approx(variance).epsilon(0.02));
  // Convergence: n = 64 ... 8192, the intervals narrower at the end than at the start.
  REQUIRE(r.convergence.size() == 8);
  CHECK(r.convergence.front().n == 64);
  CHECK(r.convergence.back().n == 8192);
  const auto width = [](const SobolIndex& s) { return s.ST_high - s.ST_low; };
  CHECK(width(r.convergence.back().indices[0]) < 0.5 * width(r.convergence.front().indices[0]));
}

TEST_CASE("Sobol indices: the G-function's closed form", "[sensitivity][sobol]") {
  double v[8], total = 1.0;
  for (int i = 0; i < 8; ++i) {
    v[i] = 1.0 / (3.0 * (1.0 + kG[i]) * (1.0 + kG[i]));
    total *= 1.0 + v[i];
  }
  const double variance = total - 1.0;
  const SaltelliDesign design = saltelli_design(4096, 8);
  const SobolResult r = sobol_indices(design, evaluate(design.points(), g_function));
  for (int i = 0; i < 8; ++i) {
    const double S = v[i] / variance, ST = v[i] * total / (1.0 + v[i]) / variance;
    check_within(S, r.indices[i].S, r.indices[i].S_low, r.indices[i].S_high, "S");
    check_within(ST, r.indices[i].ST, r.indices[i].ST_low, r.indices[i].ST_high, "ST");
  }
  CHECK(r.variance == Approx(variance).epsilon(0.03));
}

TEST_CASE("Sobol indices: bad input refused", "[sensitivity][sobol]") {
  CHECK_THROWS_WITH(saltelli_design(1, 3), Contains("n = 1 must be at least 2"));
  const SaltelliDesign design = saltelli_design(16, 2);
  CHECK_THROWS_WITH(sobol_indices(design, Eigen::VectorXd::Zero(10)), Contains("design rows"));
  CHECK_THROWS_WITH(sobol_indices(design, Eigen::VectorXd::Constant(64, 2.0)), Contains("zero variance"));
  Eigen::VectorXd y = Eigen::VectorXd::LinSpaced(64, 0.0, 1.0);
  y[3] = std::nan("");
  CHECK_THROWS_WITH(sobol_indices(design, y), Contains("not finite"));
}

TEST_CASE("Sobol indices: an offset of the response changes nothing", "[sensitivity][sobol]") {
  // A response of mean 1000 and spread 1: uncentred, the first-order estimator would carry
  // 10^6 times the variance.
  const SaltelliDesign design = saltelli_design(1024, 3);
  Eigen::VectorXd y = evaluate(design.points(), ishigami);
  const SobolResult plain = sobol_indices(design, y);
  y.array() = 1000.0 + y.array() * 1e-3;
  const SobolResult shifted = sobol_indices(design, y);
  for (int i = 0; i < 3; ++i) {
    CHECK(shifted.indices[i].S == Approx(plain.indices[i].S).margin(1e-6));
    CHECK(shifted.indices[i].ST == Approx(plain.indices[i].ST).margin(1e-6));
  }
  CHECK(shifted.mean == Approx(1000.0 + 1e-3 * plain.mean));
}
