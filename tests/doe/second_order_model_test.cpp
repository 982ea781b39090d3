// The second-order model and its canonical analysis: Montgomery's chemical-process CCD
// (Design and Analysis of Experiments, Example 11.2) against its published fit and
// stationary point; an exact quadratic recovered; the box optimum against a dense grid; the
// line of optima of a known valley; rank-deficient designs refused.
#include <catch2/catch.hpp>

#include <cmath>

#include "doe/response_surface_design.hpp"
#include "doe/second_order_model.hpp"

using namespace cdpr;
using Catch::Matchers::Contains;

namespace {

// Example 11.2: yield against time (x1) and temperature (x2), a rotatable CCD with five centre points.
doe::SecondOrderFit montgomery() {
  const double a = std::sqrt(2.0);
  Eigen::MatrixXd x(13, 2);
  x << -1, -1, 1, -1, -1, 1, 1, 1, a, 0, -a, 0, 0, a, 0, -a, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0;
  Eigen::VectorXd y(13);
  y << 76.5, 78.0, 77.0, 79.5, 78.4, 75.6, 78.5, 77.0, 79.9, 80.3, 80.0, 79.7, 79.8;
  return doe::fit_second_order(x, y, {"x1", "x2"});
}

}  // namespace

TEST_CASE("Second-order model: Montgomery's Example 11.2, its published fit and stationary point", "[doe][rsm]") {
  const doe::SecondOrderFit fit = montgomery();
  CHECK(fit.terms == std::vector<std::string>{"(Intercept)", "x1", "x2", "x1^2", "x2^2", "x1:x2"});
  // y = 79.94 + 0.995 x1 + 0.515 x2 - 1.376 x1^2 - 1.001 x2^2 + 0.250 x1 x2
  const std::vector<double> published{79.94, 0.995, 0.515, -1.376, -1.001, 0.250};
  for (std::size_t j = 0; j < published.size(); ++j) CHECK(fit.coefficients[static_cast<Eigen::Index>(j)] == Approx(published[j]).margin(5e-4));
  CHECK(fit.r_squared == Approx(0.9828).margin(1e-4));
  CHECK(fit.adjusted_r_squared == Approx(0.9705).margin(1e-4));
  CHECK(fit.pure_error.degrees_of_freedom == 4);
  CHECK(fit.pure_error.sum_of_squares == Approx(0.2120).margin(1e-4));
  CHECK(fit.lack_of_fit.degrees_of_freedom == 3);
  CHECK(fit.lack_of_fit.sum_of_squares == Approx(0.2833).margin(1e-4));
  CHECK(fit.lack_of_fit.p_value > 0.05);  // no significant lack of fit
  CHECK(fit.regression.p_value < 1e-5);
  const doe::CanonicalAnalysis c = doe::canonical_analysis(fit);
  CHECK(c.kind == doe::StationaryKind::kMaximum);
  CHECK(c.stationary_point[0] == Approx(0.389).margin(1e-3));
  CHECK(c.stationary_point[1] == Approx(0.306).margin(1e-3));
  CHECK(c.stationary_value == Approx(80.21).margin(5e-3));
  CHECK(c.eigenvalues[0] == Approx(-1.4141).margin(1e-4));
  CHECK(c.eigenvalues[1] == Approx(-0.9634).margin(1e-4));
  // The maximum lies inside the factorial box: the box optimum is the stationary point.
  const doe::BoxOptimum best = doe::box_optimum(fit, true, Eigen::Vector2d(-1, -1), Eigen::Vector2d(1, 1));
  CHECK(best.interior);
  CHECK((best.x - c.stationary_point).norm() < 1e-12);
}

TEST_CASE("Second-order model: an exact quadratic is recovered and the box optimum beats a dense grid", "[doe][rsm]") {
  const doe::SurfaceDesign design = doe::central_composite(3, doe::CompositeKind::kFaceCentred, 3);
  const auto truth = [](const Eigen::VectorXd& x) {
    return 2.0 - x[0] + 0.5 * x[1] + 3.0 * x[2] + x[0] * x[0] - 2.0 * x[1] * x[1] + 0.5 * x[2] * x[2] + 0.7 * x[0] * x[1] -
           0.3 * x[1] * x[2];
  };
  Eigen::VectorXd y(design.coded.rows());
  for (Eigen::Index r = 0; r < y.size(); ++r) y[r] = truth(design.coded.row(r).transpose());
  const doe::SecondOrderFit fit = doe::fit_second_order(design.coded, y, {"A", "B", "C"});
  Eigen::VectorXd expected(10);
  expected << 2.0, -1.0, 0.5, 3.0, 1.0, -2.0, 0.5, 0.7, 0.0, -0.3;
  CHECK((fit.coefficients - expected).cwiseAbs().maxCoeff() < 1e-12);
  CHECK(fit.residual.sum_of_squares < 1e-20);
  CHECK(doe::canonical_analysis(fit).kind == doe::StationaryKind::kSaddle);
  for (const bool maximise : {false, true}) {
    const doe::BoxOptimum best = doe::box_optimum(fit, maximise, -Eigen::Vector3d::Ones(), Eigen::Vector3d::Ones());
    double grid = maximise ? -1e300 : 1e300;
    for (int i = 0; i <= 40; ++i) {
      for (int j = 0; j <= 40; ++j) {
        for (int k = 0; k <= 40; ++k) {
          const double v = truth(Eigen::Vector3d(-1 + i / 20.0, -1 + j / 20.0, -1 + k / 20.0));
          grid = maximise ? std::max(grid, v) : std::min(grid, v);
        }
      }
    }
    CAPTURE(maximise);
    CHECK((maximise ? best.value >= grid - 1e-12 : best.value <= grid + 1e-12));
    CHECK((best.x.array().abs() <= 1.0 + 1e-12).all());
  }
}

TEST_CASE("Second-order model: the line of optima of a valley x2 = 0.2 + 0.5 x1", "[doe][rsm]") {
  const doe::SurfaceDesign design = doe::grid_design({3, 3});
  Eigen::VectorXd y(design.coded.rows());
  for (Eigen::Index r = 0; r < y.size(); ++r) {
    const double x1 = design.coded(r, 0), x2 = design.coded(r, 1);
    y[r] = 4.0 * (x2 - 0.2 - 0.5 * x1) * (x2 - 0.2 - 0.5 * x1) + 0.1 * x1;
  }
  const doe::SecondOrderFit fit = doe::fit_second_order(design.coded, y, {"r_p", "h"});
  const doe::LineOfOptima line = doe::line_of_optima(fit, false, -1, 1, -1, 1, 21);
  CHECK(line.slope == Approx(0.5).margin(1e-12));
  CHECK(line.intercept == Approx(0.2).margin(1e-12));
  CHECK(doe::canonical_analysis(fit).kind == doe::StationaryKind::kRidge);
}

TEST_CASE("Second-order model: the saddle of a pure interaction", "[doe][rsm]") {
  // y = x1 + x1 x2: B has a zero diagonal, the stationary point is (0, -1).
  const doe::SurfaceDesign design = doe::grid_design({3, 3});
  Eigen::VectorXd y(design.coded.rows());
  for (Eigen::Index r = 0; r < y.size(); ++r) y[r] = design.coded(r, 0) + design.coded(r, 0) * design.coded(r, 1);
  const doe::CanonicalAnalysis c = doe::canonical_analysis(doe::fit_second_order(design.coded, y, {"A", "B"}));
  CHECK(c.kind == doe::StationaryKind::kSaddle);
  CHECK(c.stationary_point[0] == Approx(0.0).margin(1e-12));
  CHECK(c.stationary_point[1] == Approx(-1.0).margin(1e-12));
}

TEST_CASE("Second-order model: designs that cannot estimate it are refused", "[doe][rsm]") {
  Eigen::MatrixXd corners(4, 2);
  corners << -1, -1, 1, -1, -1, 1, 1, 1;
  CHECK_THROWS_WITH(doe::fit_second_order(corners, Eigen::VectorXd::Ones(4), {"A", "B"}),
                    Contains("6 terms: 4 runs cannot estimate it"));
  Eigen::MatrixXd two_level(8, 2);
  two_level << -1, -1, 1, -1, -1, 1, 1, 1, -1, -1, 1, -1, -1, 1, 1, 1;
  CHECK_THROWS_WITH(doe::fit_second_order(two_level, Eigen::VectorXd::Ones(8), {"A", "B"}),
                    Contains("every factor needs three levels or more"));
  Eigen::VectorXd y = Eigen::VectorXd::Ones(13);
  y[3] = NAN;
  CHECK_THROWS_WITH(doe::fit_second_order(doe::central_composite(2, doe::CompositeKind::kCircumscribed, 5).coded, y, {"A", "B"}),
                    Contains("not finite"));
}
