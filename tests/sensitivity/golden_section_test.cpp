#include "sensitivity/golden_section.hpp"

#include <cmath>
#include <limits>
#include <stdexcept>

#include <catch2/catch.hpp>

#include "tests/sensitivity/tolerances.hpp"

namespace cdpr::sensitivity {
namespace {

using test::kSearch;
using test::kSearchTolerance;

constexpr GoldenSectionOptions kGolden{kSearchTolerance, 200};

TEST_CASE("golden section finds the minimum of a unimodal function", "[sensitivity][golden]") {
  const ScalarMinimum m =
      golden_section_minimize([](double t) { return (t - 1.3) * (t - 1.3) + 2.0; }, 0.0, 4.0, kGolden);
  CHECK(m.converged);
  CHECK(m.argmin == Approx(1.3).margin(kSearch));
  CHECK(m.value == Approx(2.0).margin(kSearch));
  CHECK_FALSE(m.at_lower_end);
  CHECK_FALSE(m.at_upper_end);
  // The bracket shrinks by 1/phi per iteration: 4 * 0.618^n <= 1e-9 needs n = 46.
  CHECK(m.iterations == 46);
}

TEST_CASE("golden section returns the end of a monotone function", "[sensitivity][golden]") {
  const ScalarMinimum up = golden_section_minimize([](double t) { return t; }, 2.0, 3.0, kGolden);
  CHECK(up.argmin == 2.0);
  CHECK(up.value == 2.0);
  CHECK(up.at_lower_end);
  CHECK_FALSE(up.at_upper_end);
  const ScalarMinimum down = golden_section_minimize([](double t) { return -t; }, 2.0, 3.0, kGolden);
  CHECK(down.argmin == 3.0);
  CHECK(down.at_upper_end);
}

TEST_CASE("golden section treats non-finite values as +inf", "[sensitivity][golden]") {
  auto f = [](double t) {
    return t > 3.0 ? std::numeric_limits<double>::quiet_NaN() : (t - 1.0) * (t - 1.0);
  };
  const ScalarMinimum m = golden_section_minimize(f, 0.0, 10.0, kGolden);
  CHECK(m.argmin == Approx(1.0).margin(kSearch));
  const ScalarMinimum nowhere = golden_section_minimize(
      [](double) { return std::numeric_limits<double>::quiet_NaN(); }, 0.0, 1.0, kGolden);
  CHECK(std::isnan(nowhere.value));
}

TEST_CASE("golden section on a single point and with too few iterations", "[sensitivity][golden]") {
  const ScalarMinimum point =
      golden_section_minimize([](double t) { return t * t; }, 2.0, 2.0, kGolden);
  CHECK(point.argmin == 2.0);
  CHECK(point.value == 4.0);
  CHECK(point.converged);
  CHECK(point.iterations == 0);
  const ScalarMinimum short_run = golden_section_minimize(
      [](double t) { return (t - 0.3) * (t - 0.3); }, 0.0, 1.0, GoldenSectionOptions{1e-9, 5});
  CHECK_FALSE(short_run.converged);
  CHECK(short_run.iterations == 5);
  CHECK(std::fabs(short_run.argmin - 0.3) < std::pow(0.618034, 5));
}

TEST_CASE("bad golden-section input is rejected", "[sensitivity][golden]") {
  auto f = [](double t) { return t; };
  REQUIRE_THROWS_AS(golden_section_minimize(f, 1.0, 0.0), std::invalid_argument);
  REQUIRE_THROWS_WITH(golden_section_minimize(f, 1.0, 0.0),
                      "golden_section_minimize: lo = 1 must not exceed hi = 0 and both must be finite");
  REQUIRE_THROWS_WITH(golden_section_minimize(f, 0.0, 1.0, GoldenSectionOptions{0.0, 10}),
                      "golden_section_minimize: tolerance = 0 must be positive and finite");
  REQUIRE_THROWS_WITH(golden_section_minimize(f, 0.0, 1.0, GoldenSectionOptions{1e-6, 0}),
                      "golden_section_minimize: max_iterations = 0 must be at least 1");
  REQUIRE_THROWS_WITH(golden_section_minimize(std::function<double(double)>{}, 0.0, 1.0),
                      "golden_section_minimize: the function is empty");
}

}  // namespace
}  // namespace cdpr::sensitivity
