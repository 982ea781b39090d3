#include "sensitivity/line_fit.hpp"

#include <cmath>
#include <limits>
#include <stdexcept>
#include <vector>

#include <catch2/catch.hpp>

#include "tests/sensitivity/tolerances.hpp"

namespace cdpr::sensitivity {
namespace {

using test::kExact;

TEST_CASE("a line through the origin is recovered exactly", "[sensitivity][line_fit]") {
  const std::vector<double> x{35.0, 50.0, 70.0, 98.0};
  std::vector<double> y;
  for (const double v : x) y.push_back(1.52 * v);
  const OriginLineFit fit = fit_line_through_origin(x, y);
  CHECK(fit.slope == Approx(1.52).margin(kExact));
  CHECK(fit.rms_residual < kExact);
  CHECK(fit.max_residual < kExact);
  CHECK(fit.count == 4);
}

TEST_CASE("least-squares residuals are orthogonal to the fitted columns",
          "[sensitivity][line_fit]") {
  const std::vector<double> x{1.0, 2.0, 3.0, 4.0, 6.0};
  const std::vector<double> y{2.9, 5.3, 6.8, 9.4, 13.1};
  const OriginLineFit origin = fit_line_through_origin(x, y);
  const LineFit line = fit_line(x, y);
  double sum_xr = 0.0;
  double sum_r = 0.0;
  double sum_xr_line = 0.0;
  double ss_origin = 0.0;
  double max_origin = 0.0;
  for (std::size_t k = 0; k < x.size(); ++k) {
    const double r = y[k] - origin.slope * x[k];
    const double r_line = y[k] - line.intercept - line.slope * x[k];
    sum_xr += x[k] * r;
    sum_r += r_line;
    sum_xr_line += x[k] * r_line;
    ss_origin += r * r;
    max_origin = std::max(max_origin, std::fabs(r));
  }
  CHECK(sum_xr == Approx(0.0).margin(kExact));
  CHECK(sum_r == Approx(0.0).margin(kExact));
  CHECK(sum_xr_line == Approx(0.0).margin(kExact));
  CHECK(origin.rms_residual == Approx(std::sqrt(ss_origin / 5.0)).epsilon(1e-12));
  CHECK(origin.max_residual == Approx(max_origin).epsilon(1e-12));
  // The free intercept can only fit better.
  CHECK(line.rms_residual <= origin.rms_residual);
  CHECK(line.count == 5);
}

TEST_CASE("an ordinary fit recovers an intercept the origin fit cannot", "[sensitivity][line_fit]") {
  const std::vector<double> x{0.0, 1.0, 2.0, 3.0};
  const std::vector<double> y{3.0, 5.0, 7.0, 9.0};  // y = 3 + 2 x
  const LineFit line = fit_line(x, y);
  CHECK(line.intercept == Approx(3.0).margin(kExact));
  CHECK(line.slope == Approx(2.0).margin(kExact));
  CHECK(line.rms_residual < kExact);
  CHECK(line.max_residual < kExact);
  const OriginLineFit origin = fit_line_through_origin(x, y);
  CHECK(origin.slope == Approx((5.0 + 14.0 + 27.0) / 14.0).margin(kExact));
  CHECK(origin.rms_residual > 0.5);
  CHECK(origin.max_residual == Approx(3.0).margin(kExact));  // at x = 0
}

TEST_CASE("bad fit input is rejected with the value and the limit", "[sensitivity][line_fit]") {
  REQUIRE_THROWS_AS(fit_line_through_origin({1.0, 2.0, 3.0}, {1.0, 2.0}), std::invalid_argument);
  REQUIRE_THROWS_WITH(fit_line_through_origin({1.0, 2.0, 3.0}, {1.0, 2.0}),
                      "fit_line_through_origin: x has 3 values but y has 2; sizes must match");
  REQUIRE_THROWS_WITH(fit_line_through_origin({}, {}),
                      "fit_line_through_origin: 0 point(s) given; at least 1 required");
  REQUIRE_THROWS_WITH(fit_line_through_origin({0.0, 0.0}, {1.0, 2.0}),
                      "fit_line_through_origin: every x is 0; the slope is undetermined");
  REQUIRE_THROWS_WITH(
      fit_line_through_origin({1.0, 2.0}, {1.0, std::numeric_limits<double>::quiet_NaN()}),
      "fit_line_through_origin: point 1 (2, nan) must be finite");
  REQUIRE_THROWS_WITH(fit_line({1.0}, {1.0}), "fit_line: 1 point(s) given; at least 2 required");
  REQUIRE_THROWS_WITH(fit_line({1.5, 1.5}, {1.0, 2.0}),
                      "fit_line: every x equals 1.5; the slope is undetermined");
}

}  // namespace
}  // namespace cdpr::sensitivity
