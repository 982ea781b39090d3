#include "doe/lenth.hpp"

#include <catch2/catch.hpp>

#include "tests/doe/tolerances.hpp"

namespace cdpr::doe {
namespace {

using test::kExact;
using test::kLenthTable;
using test::kReference;

TEST_CASE("Lenth's PSE, ME and SME on a hand-computed case", "[doe][lenth]") {
  // m = 7 effects: -2, 1, 0.5, 8, -0.25, 0.75, 3.
  // |c| sorted: 0.25 0.5 0.75 1 2 3 8, median 1, so s0 = 1.5 * 1 = 1.5.
  // 2.5 s0 = 3.75 drops 8; median of 0.25 0.5 0.75 1 2 3 is (0.75 + 1) / 2 = 0.875,
  // so PSE = 1.5 * 0.875 = 1.3125.
  // d = 7/3; t_{0.975, 7/3} = 3.764123072 and, with gamma = (1 + 0.95^(1/7)) / 2
  // = 0.996349584, t_{gamma, 7/3} = 9.008307114 (mpmath; Lenth 1989 tabulates 3.76 and
  // 9.01 for m = 7), so ME = 4.940411532 and SME = 11.823403087.
  Eigen::VectorXd effects(7);
  effects << -2.0, 1.0, 0.5, 8.0, -0.25, 0.75, 3.0;
  const LenthResult lenth = lenth_analysis(effects);
  CHECK(lenth.s0 == Approx(1.5).margin(kExact));
  CHECK(lenth.pse == Approx(1.3125).margin(kExact));
  CHECK(lenth.degrees_of_freedom == Approx(7.0 / 3.0).margin(kExact));
  CHECK(lenth.t_me == Approx(3.764123072).margin(kReference));
  CHECK(lenth.t_sme == Approx(9.008307114).margin(kReference));
  CHECK(lenth.t_me == Approx(3.76).margin(kLenthTable));
  CHECK(lenth.t_sme == Approx(9.01).margin(kLenthTable));
  CHECK(lenth.me == Approx(4.940411532).margin(kReference));
  CHECK(lenth.sme == Approx(11.823403087).margin(kReference));
}

TEST_CASE("Lenth's t factors for m = 15 and 31 match Lenth's table", "[doe][lenth]") {
  // Lenth (1989), Table 1: m = 15 gives 2.57 and 5.22; m = 31 gives 2.22 and 4.22.
  const LenthResult m15 = lenth_analysis(Eigen::VectorXd::LinSpaced(15, 1.0, 15.0));
  CHECK(m15.t_me == Approx(2.57).margin(kLenthTable));
  CHECK(m15.t_sme == Approx(5.22).margin(kLenthTable));
  const LenthResult m31 = lenth_analysis(Eigen::VectorXd::LinSpaced(31, 1.0, 31.0));
  CHECK(m31.t_me == Approx(2.22).margin(kLenthTable));
  CHECK(m31.t_sme == Approx(4.22).margin(kLenthTable));
}

TEST_CASE("Lenth's method with mostly zero effects gives PSE 0", "[doe][lenth]") {
  Eigen::VectorXd effects = Eigen::VectorXd::Zero(7);
  effects(2) = 5.0;
  const LenthResult lenth = lenth_analysis(effects);
  CHECK(lenth.pse == 0.0);
  CHECK(lenth.me == 0.0);
  CHECK(lenth.sme == 0.0);
}

TEST_CASE("Lenth's method rejects bad input", "[doe][lenth]") {
  REQUIRE_THROWS_WITH(lenth_analysis(Eigen::VectorXd()),
                      "Lenth's method needs at least one effect, got 0");
  REQUIRE_THROWS_WITH(lenth_analysis(Eigen::VectorXd::Ones(3), 1.5),
                      "Lenth's method: alpha = 1.500000 must lie in (0, 1)");
}

}  // namespace
}  // namespace cdpr::doe
