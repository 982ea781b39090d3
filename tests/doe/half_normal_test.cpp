#include "doe/half_normal.hpp"

#include <catch2/catch.hpp>

#include "tests/doe/tolerances.hpp"

namespace cdpr::doe {
namespace {

using test::kReference;

TEST_CASE("half-normal plot sorts |effects| and pairs them with half-normal quantiles",
          "[doe][half_normal]") {
  EffectTable table;
  table.effects = {{"A", 1, -3.0}, {"B", 2, 1.0}, {"A:B", 3, 2.0}};
  const std::vector<HalfNormalPoint> points = half_normal_plot(table);
  REQUIRE(points.size() == 3);
  CHECK(points[0].label == "B");
  CHECK(points[1].label == "A:B");
  CHECK(points[2].label == "A");
  CHECK(points[2].abs_effect == 3.0);
  // Phi^-1(0.5 + 0.5 (i - 0.5) / 3) for i = 1, 2, 3 (mpmath).
  CHECK(points[0].quantile == Approx(0.2104283942479248).margin(kReference));
  CHECK(points[1].quantile == Approx(0.6744897501960817).margin(kReference));
  CHECK(points[2].quantile == Approx(1.3829941271006388).margin(kReference));
  REQUIRE_THROWS_WITH(half_normal_plot(EffectTable{}),
                      "half-normal plot needs at least one effect, got 0");
}

}  // namespace
}  // namespace cdpr::doe
