#include "sensitivity/uncertainty_band.hpp"

#include <cmath>
#include <limits>
#include <stdexcept>
#include <vector>

#include <catch2/catch.hpp>

#include "tests/sensitivity/tolerances.hpp"
#include "tests/test_values.hpp"

namespace cdpr::sensitivity {
namespace {

using test::kExact;

using cdpr::test::kNan;

Eigen::VectorXd evaluate(const std::vector<double>& e, double (*f)(double)) {
  Eigen::VectorXd r(static_cast<Eigen::Index>(e.size()));
  for (std::size_t k = 0; k < e.size(); ++k) r(static_cast<Eigen::Index>(k)) = f(e[k]);
  return r;
}

double inverse(double e) { return 1.0 / e; }
double affine(double e) { return 3.0 + 2.0 * e; }

TEST_CASE("the band of a decreasing response over a sweep", "[sensitivity][band]") {
  const std::vector<double> e = Grid1D::linspace(1.0, 3.0, 21).values();
  const UncertaintyBand band = uncertainty_band(e, evaluate(e, inverse), 2.0);
  CHECK_FALSE(band.nominal_interpolated);
  CHECK(band.nominal == 0.5);
  CHECK(band.min == Approx(1.0 / 3.0).margin(kExact));
  CHECK(band.max == 1.0);
  CHECK(band.argmin == 3.0);
  CHECK(band.argmax == 1.0);
  CHECK(band.minus == Approx(0.5 - 1.0 / 3.0).margin(kExact));
  CHECK(band.plus == Approx(0.5).margin(kExact));
  CHECK(band.relative_width == Approx((1.0 - 1.0 / 3.0) / 0.5).margin(kExact));
  CHECK(band.count == 21);
  CHECK(band.excluded == 0);
  CHECK_FALSE(band.has_exclusions);
  // minus + plus is the full width, for any nominal inside the sweep.
  CHECK(band.minus + band.plus == Approx(band.max - band.min).margin(kExact));
}

TEST_CASE("a nominal between sweep values is interpolated linearly", "[sensitivity][band]") {
  const std::vector<double> e = Grid1D::linspace(1.0, 3.0, 21).values();
  const UncertaintyBand band = uncertainty_band(e, evaluate(e, affine), 2.05);
  CHECK(band.nominal_interpolated);
  CHECK(band.nominal == Approx(affine(2.05)).margin(kExact));  // exact for an affine response
  CHECK(band.min == 5.0);
  CHECK(band.max == 9.0);
  CHECK(band.minus == Approx(affine(2.05) - 5.0).margin(kExact));
  CHECK(band.plus == Approx(9.0 - affine(2.05)).margin(kExact));
  // At the ends of the sweep the band is one-sided.
  CHECK(uncertainty_band(e, evaluate(e, affine), 1.0).minus == 0.0);
  CHECK(uncertainty_band(e, evaluate(e, affine), 3.0).plus == 0.0);
}

TEST_CASE("non-finite responses are excluded and counted", "[sensitivity][band]") {
  const std::vector<double> e{1.0, 1.5, 2.0, 2.5, 3.0};
  Eigen::VectorXd r(5);
  r << 4.0, kNan, 2.0, 1.5, std::numeric_limits<double>::infinity();
  const UncertaintyBand band = uncertainty_band(e, r, 2.0);
  CHECK(band.count == 3);
  CHECK(band.excluded == 2);
  CHECK(band.has_exclusions);
  CHECK(band.min == 1.5);
  CHECK(band.max == 4.0);
  CHECK(band.nominal == 2.0);
  // A nominal that depends on a failed response is NaN, and so is what derives from it.
  const UncertaintyBand at_hole = uncertainty_band(e, r, 1.25);
  CHECK(std::isnan(at_hole.nominal));
  CHECK(std::isnan(at_hole.minus));
  CHECK(std::isnan(at_hole.relative_width));
  CHECK(at_hole.min == 1.5);
  // Nothing finite: no band, everything excluded.
  const UncertaintyBand empty = uncertainty_band({1.0, 2.0}, Eigen::VectorXd::Constant(2, kNan), 1.5);
  CHECK(empty.count == 0);
  CHECK(empty.excluded == 2);
  CHECK(std::isnan(empty.min));
  CHECK(std::isnan(empty.max));
}

TEST_CASE("the band of a one-parameter sweep", "[sensitivity][band]") {
  const Sweep1D sweep = sweep_1d(Grid1D::linspace(150e9, 250e9, 11),
                                 [](double e) { return 1e12 / e; }, serial_for());
  const UncertaintyBand band = uncertainty_band(sweep, 200e9);
  CHECK(band.nominal == Approx(5.0).margin(kExact));
  CHECK(band.relative_width == Approx((1e12 / 150e9 - 4.0) / 5.0).margin(kExact));
}

TEST_CASE("bad band input is rejected with the value and the limit", "[sensitivity][band]") {
  REQUIRE_THROWS_AS(uncertainty_band({1.0, 2.0, 3.0}, Eigen::VectorXd::Zero(2), 2.0),
                    std::invalid_argument);
  REQUIRE_THROWS_WITH(uncertainty_band({1.0, 2.0, 3.0}, Eigen::VectorXd::Zero(2), 2.0),
                      "uncertainty_band: parameters has 3 values but responses has 2; sizes must match");
  REQUIRE_THROWS_WITH(uncertainty_band({1.0, 2.0, 3.0}, Eigen::VectorXd::Zero(3), 3.5),
                      "uncertainty_band: nominal parameter 3.5 lies outside the sweep range [1, 3]");
  REQUIRE_THROWS_WITH(uncertainty_band({1.0, 2.0, 3.0}, Eigen::VectorXd::Zero(3), kNan),
                      "uncertainty_band: nominal parameter nan lies outside the sweep range [1, 3]");
  REQUIRE_THROWS_WITH(uncertainty_band({}, Eigen::VectorXd(), 1.0),
                      "uncertainty_band: parameter has 0 values; at least 1 is required");
  REQUIRE_THROWS_WITH(uncertainty_band({2.0, 1.0}, Eigen::VectorXd::Zero(2), 1.5),
                      "uncertainty_band: parameter value 1 = 1 must exceed the previous value 2; "
                      "values must be strictly increasing");
}

}  // namespace
}  // namespace cdpr::sensitivity
