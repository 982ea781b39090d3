#include "sensitivity/sweep.hpp"

#include <atomic>
#include <cmath>
#include <cstring>
#include <limits>
#include <stdexcept>

#include <catch2/catch.hpp>
#include <tbb/global_control.h>
#include "tests/test_values.hpp"

namespace cdpr::sensitivity {
namespace {

using cdpr::test::kNan;

// A response with enough floating-point work that any change of evaluation would show,
// failing (NaN) on a band of cells.
double wavy(double x, double y) {
  if (std::fabs(x - y) < 0.05) return kNan;
  return std::sin(3.0 * x) * std::exp(-0.1 * y) + std::log1p(x * x + y * y) / (1.0 + x);
}

bool bitwise_equal(const Eigen::MatrixXd& a, const Eigen::MatrixXd& b) {
  return a.rows() == b.rows() && a.cols() == b.cols() &&
         std::memcmp(a.data(), b.data(), sizeof(double) * static_cast<std::size_t>(a.size())) == 0;
}

TEST_CASE("linspace includes both ends and spaces values evenly", "[sensitivity][sweep]") {
  const Grid1D g = Grid1D::linspace(35.0, 98.0, 64);
  REQUIRE(g.size() == 64);
  CHECK(g.front() == 35.0);
  CHECK(g.back() == 98.0);
  for (std::size_t i = 0; i < g.size(); ++i) CHECK(g[i] == Approx(35.0 + i).margin(1e-12));
  const Grid1D explicit_grid({1.0, 2.5, 7.0});
  CHECK(explicit_grid.values() == std::vector<double>{1.0, 2.5, 7.0});
  CHECK(Grid1D({4.0}).size() == 1);
}

// Under ThreadSanitizer (scripts/reliability.sh) this case is also the regression for the
// report it made before tbb_parallel_for told TSan of TBB's hand-over: the caller destroying
// the loop's std::function after the loop "raced" with the workers that had called it.
TEST_CASE("a one-parameter sweep evaluates the response at every value", "[sensitivity][sweep]") {
  const Grid1D e = Grid1D::linspace(1.0, 3.0, 5);
  auto response = [](double v) { return v > 2.9 ? std::numeric_limits<double>::infinity() : v * v; };
  for (const ParallelFor& parallel : {serial_for(), tbb_parallel_for()}) {
    const Sweep1D s = sweep_1d(e, response, parallel);
    REQUIRE(s.values.size() == 5);
    CHECK(s.x == e.values());
    CHECK(s.values(0) == 1.0);
    CHECK(s.values(2) == 4.0);
    CHECK(std::isnan(s.values(4)));  // an infinite response is a failed point
    CHECK(s.failed == 1);
  }
}

TEST_CASE("a two-parameter sweep skips inadmissible cells and counts failures",
          "[sensitivity][sweep]") {
  const Grid1D r_p = Grid1D::linspace(0.0, 4.0, 5);
  const Grid1D h = Grid1D::linspace(0.0, 4.0, 5);
  std::atomic<int> calls{0};
  auto response = [&calls](double x, double y) {
    ++calls;
    return x == 1.0 && y == 3.0 ? kNan : 10.0 * x + y;
  };
  const Map2D map = sweep_2d(r_p, h, response, [](double x, double y) { return y >= x; });
  CHECK(calls == 15);  // the triangle y >= x of a 5 x 5 grid
  CHECK(map.not_evaluated == 10);
  CHECK(map.failed == 1);
  REQUIRE(map.values.rows() == 5);
  REQUIRE(map.values.cols() == 5);
  for (Eigen::Index i = 0; i < 5; ++i) {
    for (Eigen::Index j = 0; j < 5; ++j) {
      if (j < i || (i == 1 && j == 3)) {
        CHECK(std::isnan(map.values(i, j)));
      } else {
        CHECK(map.values(i, j) == 10.0 * static_cast<double>(i) + static_cast<double>(j));
      }
    }
  }
  const Map2D full = sweep_2d(r_p, h, [](double x, double y) { return x - y; });
  CHECK(full.not_evaluated == 0);
  CHECK(full.failed == 0);
  CHECK(full.values(4, 1) == 3.0);
}

TEST_CASE("serial and TBB evaluation give bitwise identical maps", "[sensitivity][sweep]") {
  const Grid1D x = Grid1D::linspace(0.0, 7.0, 83);
  const Grid1D y = Grid1D::linspace(-2.0, 9.0, 67);
  auto above = [](double a, double b) { return b >= a - 3.0; };
  const Map2D serial = sweep_2d(x, y, wavy, above, serial_for());
  REQUIRE(serial.failed > 0);
  REQUIRE(serial.not_evaluated > 0);
  for (const int threads : {1, 2}) {
    tbb::global_control control(tbb::global_control::max_allowed_parallelism,
                                static_cast<std::size_t>(threads));
    const Map2D parallel = sweep_2d(x, y, wavy, above, tbb_parallel_for());
    CHECK(bitwise_equal(serial.values, parallel.values));
    CHECK(parallel.failed == serial.failed);
    CHECK(parallel.not_evaluated == serial.not_evaluated);
    const Sweep1D line = sweep_1d(x, [](double v) { return wavy(v, 1.0); });
    const Sweep1D line_serial = sweep_1d(x, [](double v) { return wavy(v, 1.0); }, serial_for());
    CHECK(std::memcmp(line.values.data(), line_serial.values.data(),
                      sizeof(double) * x.size()) == 0);
  }
}

TEST_CASE("an exception thrown by a response reaches the caller", "[sensitivity][sweep]") {
  auto throwing = [](double x, double) -> double {
    if (x > 0.5) throw std::runtime_error("model failed at x = " + std::to_string(x));
    return x;
  };
  const Grid1D g = Grid1D::linspace(0.0, 1.0, 11);
  CHECK_THROWS_AS(sweep_2d(g, g, throwing, {}, serial_for()), std::runtime_error);
  CHECK_THROWS_AS(sweep_2d(g, g, throwing, {}, tbb_parallel_for()), std::runtime_error);
}

TEST_CASE("bad grids and sweeps are rejected with the value and the limit",
          "[sensitivity][sweep]") {
  REQUIRE_THROWS_AS(Grid1D({}), std::invalid_argument);
  REQUIRE_THROWS_WITH(Grid1D({}), "Grid1D: grid has 0 values; at least 1 is required");
  REQUIRE_THROWS_WITH(Grid1D({1.0, 2.0, 2.0}),
                      "Grid1D: grid value 2 = 2 must exceed the previous value 2; values must "
                      "be strictly increasing");
  REQUIRE_THROWS_WITH(Grid1D({1.0, kNan}), "Grid1D: grid value 1 = nan must be finite");
  REQUIRE_THROWS_WITH(Grid1D::linspace(0.0, 1.0, 1), "linspace: n = 1 must be at least 2");
  REQUIRE_THROWS_WITH(Grid1D::linspace(0.0, 1.0, 0), "linspace: n = 0 must be at least 2");
  REQUIRE_THROWS_WITH(Grid1D::linspace(0.15, 0.1, 3),
                      "linspace: lo = 0.15 must be below hi = 0.1 and both must be finite");
  const Grid1D g = Grid1D::linspace(0.0, 1.0, 3);
  REQUIRE_THROWS_WITH(sweep_1d(g, std::function<double(double)>{}),
                      "sweep_1d: the response function is empty");
  REQUIRE_THROWS_WITH(sweep_2d(g, g, [](double, double) { return 0.0; }, {}, ParallelFor{}),
                      "sweep_2d: the parallel evaluator is empty");
}

// Hidden: run only by scripts/reliability.sh under ThreadSanitizer, which must report it. The
// responses add to one plain counter with no lock: a real race between two bodies, which
// tbb_parallel_for's hand-over annotations must leave visible.
TEST_CASE("a race between two sweep bodies is reported by ThreadSanitizer", "[.][tsan_canary]") {
  double shared_sum = 0.0;
  auto racy = [&shared_sum](double x) {
    double v = x;
    for (int k = 0; k < 200; ++k) v = std::sin(v) + 0.5 * std::cos(1.3 * v + k);
    shared_sum += v;
    return v;
  };
  const Sweep1D s = sweep_1d(Grid1D::linspace(0.0, 1.0, 4000), racy, tbb_parallel_for());
  CHECK(std::isfinite(shared_sum));
  CHECK(s.failed == 0);
}

}  // namespace
}  // namespace cdpr::sensitivity
