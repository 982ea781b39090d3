#include "sensitivity/minima_locus.hpp"

#include <cmath>
#include <limits>
#include <stdexcept>
#include <vector>

#include <catch2/catch.hpp>

#include "sensitivity/line_fit.hpp"
#include "tests/sensitivity/tolerances.hpp"
#include "tests/test_values.hpp"

namespace cdpr::sensitivity {
namespace {

using test::kExact;

using cdpr::test::kNan;

// g(x, y) = (y - 2.5 x)^2 + 0.1 x^2: for each x the minimum over y is at y = 2.5 x; for
// each y the minimum over x is at x = 2.5 y / 6.35, i.e. on y = 2.54 x.
double synthetic(double x, double y) { return (y - 2.5 * x) * (y - 2.5 * x) + 0.1 * x * x; }

TEST_CASE("the locus of minima of a synthetic map lies on y = 2.5 x", "[sensitivity][minima]") {
  const Map2D map = sweep_2d(Grid1D::linspace(1.0, 10.0, 19), Grid1D::linspace(0.0, 30.0, 47),
                             synthetic, {}, serial_for());
  const MinimaLocus locus = minima_locus(map, MinimizeOver::kY, Refinement::kParabola);
  CHECK(locus.over == MinimizeOver::kY);
  CHECK(locus.skipped.empty());
  REQUIRE(locus.points.size() == 19);
  for (std::size_t i = 0; i < locus.points.size(); ++i) {
    const LocusPoint& p = locus.points[i];
    CHECK(p.i == i);
    CHECK(p.x == map.x[i]);
    CHECK(p.refined);
    CHECK_FALSE(p.on_boundary);
    // g is quadratic in y, so the parabola through three samples is exact.
    CHECK(p.y == Approx(2.5 * p.x).margin(kExact));
    CHECK(p.value == Approx(0.1 * p.x * p.x).margin(kExact));
    CHECK(std::fabs(map.y[p.j] - p.y) <= 0.5 * (30.0 / 46.0) + kExact);
  }
  const OriginLineFit fit = fit_line_through_origin(locus_x(locus), locus_y(locus));
  CHECK(fit.slope == Approx(2.5).margin(kExact));
  CHECK(fit.rms_residual < kExact);
  CHECK(fit.count == 19);

  // Without refinement the locus is the grid nodes, within half a spacing of the line.
  const MinimaLocus coarse = minima_locus(map, MinimizeOver::kY, Refinement::kNone);
  const double dy = 30.0 / 46.0;
  for (const LocusPoint& p : coarse.points) {
    CHECK_FALSE(p.refined);
    CHECK(p.y == map.y[p.j]);
    CHECK(std::fabs(p.y - 2.5 * p.x) <= 0.5 * dy + kExact);
  }
  const OriginLineFit coarse_fit = fit_line_through_origin(locus_x(coarse), locus_y(coarse));
  CHECK(std::fabs(coarse_fit.slope - 2.5) < 0.05);
  CHECK(coarse_fit.rms_residual > fit.rms_residual);
}

TEST_CASE("parabolic refinement is exact on an uneven grid", "[sensitivity][minima]") {
  std::vector<double> y;
  for (int j = 0; j <= 40; ++j) y.push_back(30.0 * std::pow(j / 40.0, 1.3));
  const Map2D map =
      sweep_2d(Grid1D::linspace(2.0, 10.0, 9), Grid1D(y), synthetic, {}, serial_for());
  const MinimaLocus locus = minima_locus(map);
  REQUIRE(locus.points.size() == 9);
  for (const LocusPoint& p : locus.points) CHECK(p.y == Approx(2.5 * p.x).margin(kExact));
}

TEST_CASE("minimising over x gives the other locus, y = 2.54 x", "[sensitivity][minima]") {
  const Map2D map = sweep_2d(Grid1D::linspace(0.0, 12.0, 49), Grid1D::linspace(5.0, 25.0, 21),
                             synthetic, {}, serial_for());
  const MinimaLocus locus = minima_locus(map, MinimizeOver::kX);
  REQUIRE(locus.points.size() == 21);
  for (std::size_t j = 0; j < locus.points.size(); ++j) {
    const LocusPoint& p = locus.points[j];
    CHECK(p.j == j);
    CHECK(p.y == map.y[j]);
    CHECK(p.x == Approx(2.5 * p.y / 6.35).margin(kExact));
  }
  const OriginLineFit fit = fit_line_through_origin(locus_x(locus), locus_y(locus));
  CHECK(fit.slope == Approx(2.54).margin(kExact));
}

TEST_CASE("minima on the edge of the grid or of the admissible set are flagged",
          "[sensitivity][minima]") {
  // g = (y - 0.5 x)^2 over the triangle y >= x: the unconstrained minimum y = 0.5 x is
  // outside, so each line's minimum is its first admissible node, y = x.
  const Map2D map = sweep_2d(Grid1D::linspace(0.0, 4.0, 5), Grid1D::linspace(0.0, 3.0, 4),
                             [](double x, double y) { return (y - 0.5 * x) * (y - 0.5 * x); },
                             [](double x, double y) { return y >= x; }, serial_for());
  const MinimaLocus locus = minima_locus(map);
  REQUIRE(locus.skipped == std::vector<std::size_t>{4});  // x = 4: no admissible y
  REQUIRE(locus.points.size() == 4);
  CHECK(locus.points[0].y == 0.0);  // x = 0: minimum at y = 0, the first grid node
  for (std::size_t i = 0; i < 4; ++i) {
    CHECK(locus.points[i].on_boundary);
    CHECK_FALSE(locus.points[i].refined);
    CHECK(locus.points[i].j == i);
  }
  CHECK(locus.points[2].y == 2.0);

  // A failed cell next to an interior minimum makes it a boundary minimum too.
  Map2D holed = sweep_2d(Grid1D::linspace(1.0, 2.0, 2), Grid1D::linspace(0.0, 6.0, 13),
                         synthetic, {}, serial_for());
  holed.values(0, 6) = kNan;  // y = 3, next to the minimum y = 2.5 of x = 1
  const MinimaLocus with_hole = minima_locus(holed);
  REQUIRE(with_hole.points.size() == 2);
  CHECK(with_hole.points[0].y == 2.5);
  CHECK(with_hole.points[0].on_boundary);
  CHECK_FALSE(with_hole.points[0].refined);
  CHECK(with_hole.points[1].y == Approx(5.0).margin(kExact));
  CHECK_FALSE(with_hole.points[1].on_boundary);
}

TEST_CASE("a map whose shape is inconsistent is rejected", "[sensitivity][minima]") {
  Map2D map;
  map.x = {1.0, 2.0, 3.0};
  map.y = {1.0, 2.0};
  map.values = Eigen::MatrixXd::Zero(2, 2);
  REQUIRE_THROWS_WITH(minima_locus(map),
                      "minima_locus: map values are 2 x 2 but the axes are 3 x 2; sizes must match");
  map.x = {};
  REQUIRE_THROWS_WITH(minima_locus(map), "minima_locus: map x has 0 values; at least 1 is required");
}

}  // namespace
}  // namespace cdpr::sensitivity
