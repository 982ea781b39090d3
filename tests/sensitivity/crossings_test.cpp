#include "sensitivity/crossings.hpp"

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

Eigen::VectorXd on(const std::vector<double>& s, double a, double b) {  // a + b s
  Eigen::VectorXd y(static_cast<Eigen::Index>(s.size()));
  for (std::size_t k = 0; k < s.size(); ++k) y(static_cast<Eigen::Index>(k)) = a + b * s[k];
  return y;
}

TEST_CASE("two lines cross where they analytically do", "[sensitivity][crossings]") {
  // y1 = 2 s - 1 and y2 = 2 - s meet at s = 1, y = 1; y1 - y2 = 3 s - 3 goes - to +.
  const std::vector<double> s = Grid1D::linspace(0.0, 3.0, 8).values();  // s = 1 between nodes
  const Crossings c = find_crossings(s, on(s, -1.0, 2.0), on(s, 2.0, -1.0));
  REQUIRE(c.points.size() == 1);
  CHECK(c.points[0].s == Approx(1.0).margin(kExact));
  CHECK(c.points[0].y == Approx(1.0).margin(kExact));
  CHECK(c.points[0].segment == 2);
  CHECK_FALSE(c.points[0].at_node);
  CHECK(c.points[0].direction == 1);
  CHECK(c.skipped_segments == 0);
  // Swapping the curves reverses the direction only.
  const Crossings swapped = find_crossings(s, on(s, 2.0, -1.0), on(s, -1.0, 2.0));
  REQUIRE(swapped.points.size() == 1);
  CHECK(swapped.points[0].s == Approx(1.0).margin(kExact));
  CHECK(swapped.points[0].direction == -1);
}

TEST_CASE("a crossing on a sample is reported once, at the node", "[sensitivity][crossings]") {
  const std::vector<double> s = Grid1D::linspace(0.0, 3.0, 7).values();  // s = 1 is node 2
  const Crossings c = find_crossings(s, on(s, -1.0, 2.0), on(s, 2.0, -1.0));
  REQUIRE(c.points.size() == 1);
  CHECK(c.points[0].s == 1.0);
  CHECK(c.points[0].at_node);
  CHECK(c.points[0].segment == 2);
  CHECK(c.points[0].direction == 1);
  // Curves that touch without changing order give a node crossing with direction 0.
  const std::vector<double> t{-1.0, 0.0, 1.0};
  Eigen::VectorXd parabola(3);
  parabola << 1.0, 0.0, 1.0;
  const Crossings touch = find_crossings(t, parabola, Eigen::VectorXd::Zero(3));
  REQUIRE(touch.points.size() == 1);
  CHECK(touch.points[0].s == 0.0);
  CHECK(touch.points[0].direction == 0);
}

TEST_CASE("curves computed at E_min and E_max cross at the pivot", "[sensitivity][crossings]") {
  // y(s; E) = (s - 2)(E - 1.5) + 1: every E gives a line through (2, 1).
  const Grid1D path = Grid1D::linspace(0.0, 5.0, 12);
  auto at = [&path](double e) {
    return sweep_1d(path, [e](double s) { return (s - 2.0) * (e - 1.5) + 1.0; }, serial_for());
  };
  const Crossings c = find_crossings(at(1.0), at(2.0));
  REQUIRE(c.points.size() == 1);
  CHECK(c.points[0].s == Approx(2.0).margin(kExact));
  CHECK(c.points[0].y == Approx(1.0).margin(kExact));
}

TEST_CASE("many crossings are found in order and NaN segments skipped", "[sensitivity][crossings]") {
  const std::vector<double> s = Grid1D::linspace(0.5, 10.0, 2000).values();
  Eigen::VectorXd y1(static_cast<Eigen::Index>(s.size()));
  for (std::size_t k = 0; k < s.size(); ++k) y1(static_cast<Eigen::Index>(k)) = std::sin(s[k]);
  const Eigen::VectorXd zero = Eigen::VectorXd::Zero(y1.size());
  const Crossings c = find_crossings(s, y1, zero);
  REQUIRE(c.points.size() == 3);
  const double pi = std::acos(-1.0);
  for (std::size_t m = 0; m < 3; ++m) {
    // Linear interpolation of sin near a root: error of order h^2 sin''/8, tiny here.
    CHECK(c.points[m].s == Approx(pi * static_cast<double>(m + 1)).margin(1e-6));
    CHECK(c.points[m].direction == (m % 2 == 0 ? -1 : 1));
  }
  // Knock out the sample just after the second root: its two segments are skipped and
  // that crossing is lost; the others stay.
  const std::size_t hole = c.points[1].segment + 1;
  y1(static_cast<Eigen::Index>(hole)) = kNan;
  const Crossings holed = find_crossings(s, y1, zero);
  CHECK(holed.skipped_segments == 2);
  REQUIRE(holed.points.size() == 2);
  CHECK(holed.points[0].s == Approx(pi).margin(1e-6));
  CHECK(holed.points[1].s == Approx(3.0 * pi).margin(1e-6));
}

TEST_CASE("bad crossing input is rejected with the value and the limit", "[sensitivity][crossings]") {
  const std::vector<double> s{0.0, 1.0, 2.0};
  REQUIRE_THROWS_AS(find_crossings(s, Eigen::VectorXd::Zero(3), Eigen::VectorXd::Zero(2)),
                    std::invalid_argument);
  REQUIRE_THROWS_WITH(find_crossings(s, Eigen::VectorXd::Zero(3), Eigen::VectorXd::Zero(2)),
                      "find_crossings: s has 3 values but y2 has 2; sizes must match");
  REQUIRE_THROWS_WITH(find_crossings({1.0}, Eigen::VectorXd::Zero(1), Eigen::VectorXd::Zero(1)),
                      "find_crossings: s has 1 value(s); at least 2 are required");
  REQUIRE_THROWS_WITH(find_crossings({}, Eigen::VectorXd(), Eigen::VectorXd()),
                      "find_crossings: s has 0 value(s); at least 2 are required");
  const Sweep1D a = sweep_1d(Grid1D::linspace(0.0, 1.0, 3), [](double v) { return v; }, serial_for());
  const Sweep1D b = sweep_1d(Grid1D::linspace(0.0, 2.0, 3), [](double v) { return v; }, serial_for());
  REQUIRE_THROWS_WITH(find_crossings(a, b),
                      "find_crossings: the curves are sampled on different grids (s[1] = 0.5 vs 1)");
}

}  // namespace
}  // namespace cdpr::sensitivity
