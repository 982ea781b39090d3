#include "sensitivity/constrained_optimum.hpp"

#include <cmath>
#include <limits>
#include <stdexcept>

#include <catch2/catch.hpp>

#include "tests/sensitivity/tolerances.hpp"

namespace cdpr::sensitivity {
namespace {

using test::kExact;
using test::kSearch;
using test::kSearchTolerance;

const LineSearchOptions kLineSearch{{kSearchTolerance, 200}, 1001};

// Unconstrained minimum at (3, 1); over the triangle y >= x the minimum is the projection
// onto y = x, (2, 2), with value 2.
double bowl(double x, double y) { return (x - 3.0) * (x - 3.0) + (y - 1.0) * (y - 1.0); }
bool triangle(double x, double y) { return y >= x; }

// The paper's feasible field for the pulley parameters (mm).
bool paper_field(double r_p, double h) {
  return h >= 100.0 && h <= 150.0 && r_p >= 35.0 && r_p <= 98.0 && h >= r_p;
}

TEST_CASE("the optimum in a triangle is where it analytically is", "[sensitivity][optimum]") {
  const Grid1D g = Grid1D::linspace(0.0, 5.0, 51);
  const Map2D map = sweep_2d(g, g, bowl, {}, serial_for());
  const GridOptimum best = constrained_optimum(map, triangle);
  REQUIRE(best.found);
  CHECK(best.x == Approx(2.0).margin(kExact));
  CHECK(best.y == Approx(2.0).margin(kExact));
  CHECK(best.value == Approx(2.0).margin(kExact));
  CHECK(best.i == 20);
  CHECK(best.j == 20);
  CHECK(best.on_field_boundary);
  CHECK_FALSE(best.on_grid_edge);
  CHECK(best.feasible_nodes == 51 * 52 / 2);
  CHECK(best.non_finite == 0);

  // Unconstrained, the grid minimum is the true one and is interior.
  const GridOptimum free = constrained_optimum(map, {});
  CHECK(free.x == Approx(3.0).margin(kExact));
  CHECK(free.y == Approx(1.0).margin(kExact));
  CHECK(free.value == Approx(0.0).margin(kExact));
  CHECK_FALSE(free.on_field_boundary);
  CHECK(free.feasible_nodes == 51 * 51);
}

TEST_CASE("an interior optimum of the paper's field is not on its boundary",
          "[sensitivity][optimum]") {
  auto g = [](double r_p, double h) {
    const double a = r_p - 60.0;
    const double b = h - 120.0;
    return a * a + 0.5 * b * b + 0.1 * a * b;
  };
  const Map2D map = sweep_2d(Grid1D::linspace(30.0, 100.0, 71), Grid1D::linspace(90.0, 160.0, 71),
                             g, triangle, serial_for());
  const GridOptimum best = constrained_optimum(map, paper_field);
  REQUIRE(best.found);
  CHECK(best.x == 60.0);
  CHECK(best.y == 120.0);
  CHECK(best.value == 0.0);
  CHECK_FALSE(best.on_field_boundary);
  CHECK_FALSE(best.on_grid_edge);
  CHECK(best.feasible_nodes == 64 * 51);  // r_p = 35..98, h = 100..150; h >= r_p throughout
}

TEST_CASE("a field edge that coincides with the grid edge is a boundary", "[sensitivity][optimum]") {
  const Map2D map = sweep_2d(Grid1D::linspace(35.0, 98.0, 64), Grid1D::linspace(100.0, 150.0, 51),
                             [](double r_p, double h) { return r_p + h; }, triangle, serial_for());
  const GridOptimum fenced = constrained_optimum(map, paper_field);
  CHECK(fenced.x == 35.0);
  CHECK(fenced.y == 100.0);
  CHECK(fenced.on_grid_edge);
  CHECK(fenced.on_field_boundary);  // r_p = 34 and h = 99 are outside the field
  const GridOptimum open = constrained_optimum(map, {});
  CHECK(open.on_grid_edge);
  CHECK_FALSE(open.on_field_boundary);  // nothing outside the grid is declared infeasible
}

TEST_CASE("non-finite cells of the field are counted, never used", "[sensitivity][optimum]") {
  const Grid1D g = Grid1D::linspace(0.0, 5.0, 11);
  Map2D map = sweep_2d(g, g, bowl, {}, serial_for());
  map.values(4, 4) = std::numeric_limits<double>::quiet_NaN();  // (2, 2), the true optimum
  const GridOptimum best = constrained_optimum(map, triangle);
  REQUIRE(best.found);
  CHECK(best.non_finite == 1);
  CHECK(best.value == Approx(2.5).margin(kExact));  // (1.5, 1.5) or (2.5, 2.5): the first
  CHECK(best.x == 1.5);
  CHECK(best.y == 1.5);
  map.values.setConstant(std::numeric_limits<double>::quiet_NaN());
  const GridOptimum none = constrained_optimum(map, triangle);
  CHECK_FALSE(none.found);
  CHECK(none.non_finite == none.feasible_nodes);
}

TEST_CASE("a segment minimum is clipped to the field", "[sensitivity][optimum]") {
  // Along x + y = 3 the bowl is smallest at (2.5, 0.5), outside y >= x; inside, the best
  // point is where the segment leaves the field, (1.5, 1.5).
  const SegmentMinimum m = minimize_on_segment(bowl, {0.0, 3.0}, {3.0, 0.0}, triangle, kLineSearch);
  REQUIRE(m.found);
  CHECK(m.x == Approx(1.5).margin(kSearch));
  CHECK(m.y == Approx(1.5).margin(kSearch));
  CHECK(m.value == Approx(2.5).margin(kSearch));
  CHECK(m.s == Approx(1.5 * std::sqrt(2.0)).margin(kSearch));
  CHECK(m.on_field_boundary);
  CHECK_FALSE(m.at_segment_end);
  CHECK(m.intervals == 1);
  CHECK(m.converged);
  // Without the field, the unconstrained minimum along the segment.
  const SegmentMinimum free = minimize_on_segment(bowl, {0.0, 3.0}, {3.0, 0.0}, {}, kLineSearch);
  CHECK(free.x == Approx(2.5).margin(kSearch));
  CHECK(free.y == Approx(0.5).margin(kSearch));
  CHECK_FALSE(free.on_field_boundary);
  CHECK_FALSE(free.at_segment_end);
}

TEST_CASE("the optimum on a fitted line through the origin", "[sensitivity][optimum]") {
  // On h = 2.5 r_p the synthetic map is 0.1 r_p^2, smallest at the field's edge r_p = 35.
  auto g = [](double r_p, double h) { return (h - 2.5 * r_p) * (h - 2.5 * r_p) + 0.1 * r_p * r_p; };
  auto field = [](double r_p, double h) { return r_p >= 35.0 && h <= 150.0; };
  const SegmentMinimum m = minimize_on_origin_line(g, 2.5, 0.0, 100.0, field, kLineSearch);
  REQUIRE(m.found);
  CHECK(m.x == Approx(35.0).margin(kSearch));
  CHECK(m.y == Approx(87.5).margin(3.0 * kSearch));
  CHECK(m.value == Approx(122.5).margin(1e-5));
  CHECK(m.on_field_boundary);
  // An interior minimum on the line h = r_p: (r_p - 3)^2 + (r_p - 1)^2 is smallest at 2.
  const SegmentMinimum diagonal = minimize_on_origin_line(bowl, 1.0, 0.0, 5.0, triangle, kLineSearch);
  CHECK(diagonal.x == Approx(2.0).margin(kSearch));
  CHECK(diagonal.value == Approx(2.0).margin(kSearch));
  CHECK_FALSE(diagonal.on_field_boundary);
}

TEST_CASE("a line crossing the field twice is searched on both parts", "[sensitivity][optimum]") {
  auto apart = [](double x, double) { return std::fabs(x - 1.0) > 0.5; };
  const SegmentMinimum m = minimize_on_segment([](double x, double) { return (x - 1.6) * (x - 1.6); },
                                               {0.0, 0.0}, {3.0, 0.0}, apart, kLineSearch);
  CHECK(m.intervals == 2);
  CHECK(m.x == Approx(1.6).margin(kSearch));
  CHECK_FALSE(m.on_field_boundary);
  const SegmentMinimum outside = minimize_on_segment(bowl, {0.0, 0.0}, {3.0, 0.0},
                                                     [](double, double) { return false; }, kLineSearch);
  CHECK_FALSE(outside.found);
  CHECK(outside.intervals == 0);
}

TEST_CASE("bad optimum input is rejected with the value and the limit", "[sensitivity][optimum]") {
  const Grid1D g = Grid1D::linspace(0.0, 1.0, 3);
  const Map2D map = sweep_2d(g, g, bowl, {}, serial_for());
  REQUIRE_THROWS_AS(constrained_optimum(map, [](double, double) { return false; }),
                    std::invalid_argument);
  REQUIRE_THROWS_WITH(constrained_optimum(map, [](double x, double) { return x > 2.0; }),
                      "constrained_optimum: the feasible field contains none of the 3 x 3 grid nodes");
  REQUIRE_THROWS_WITH(minimize_on_segment(bowl, {1.0, 2.0}, {1.0, 2.0}),
                      "minimize_on_segment: segment from (1, 2) to itself has zero length");
  REQUIRE_THROWS_WITH(minimize_on_segment(bowl, {0.0, 0.0}, {1.0, 0.0}, {}, LineSearchOptions{{1e-9, 200}, 1}),
                      "minimize_on_segment: field_samples = 1 must be at least 2");
  REQUIRE_THROWS_WITH(minimize_on_origin_line(bowl, 1.0, 5.0, 5.0),
                      "minimize_on_origin_line: x_lo = 5 must be below x_hi = 5 and both, and "
                      "slope = 1, must be finite");
}

}  // namespace
}  // namespace cdpr::sensitivity
