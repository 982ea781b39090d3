#include "doe/effects.hpp"

#include <cmath>
#include <random>
#include <string>

#include <catch2/catch.hpp>

#include "tests/doe/tolerances.hpp"

namespace cdpr::doe {
namespace {

using test::kExact;

// Coded column of a word in a plan.
Eigen::VectorXd column(const FractionalPlan& plan, const std::string& word) {
  const Eigen::MatrixXd x = plan.plan().coded();
  Eigen::VectorXd c = Eigen::VectorXd::Ones(x.rows());
  std::size_t start = 0;
  while (true) {
    const std::size_t stop = word.find(':', start);
    c.array() *= x.col(static_cast<Eigen::Index>(
                           plan.plan().factor_index(word.substr(start, stop - start))))
                     .array();
    if (stop == std::string::npos) return c;
    start = stop + 1;
  }
}

// Uniform in [-1, 1) from the top 53 bits, the same on every standard library.
Eigen::VectorXd random_response(Eigen::Index n, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  Eigen::VectorXd y(n);
  for (Eigen::Index i = 0; i < n; ++i) {
    y(i) = 2.0 * static_cast<double>(rng() >> 11) * 0x1.0p-53 - 1.0;
  }
  return y;
}

void check_agree(const EffectTable& a, const EffectTable& b) {
  REQUIRE(a.effects.size() == b.effects.size());
  CHECK(a.grand_mean == Approx(b.grand_mean).margin(kExact));
  for (std::size_t j = 0; j < a.effects.size(); ++j) {
    CHECK(a.effects[j].label == b.effects[j].label);
    CHECK(a.effects[j].value == Approx(b.effects[j].value).margin(kExact));
  }
}

TEST_CASE("effects of a 2^3 recover twice the known coefficients", "[doe][effects]") {
  const FractionalPlan plan(two_level_factors({"J", "h", "r_p"}));
  // y = 10 + 1.5 J - 2 h + 0.5 J h + 3 r_p - 0.25 J h r_p
  const Eigen::VectorXd y = 10.0 + 1.5 * column(plan, "J").array() -
                            2.0 * column(plan, "h").array() +
                            0.5 * column(plan, "J:h").array() +
                            3.0 * column(plan, "r_p").array() -
                            0.25 * column(plan, "J:h:r_p").array();
  for (const EffectTable& table : {yates_effects(plan, y), least_squares_effects(plan, y)}) {
    CHECK(table.grand_mean == Approx(10.0).margin(kExact));
    REQUIRE(table.effects.size() == 7);
    const std::vector<std::string> labels{"J", "h", "J:h", "r_p", "J:r_p", "h:r_p", "J:h:r_p"};
    const std::vector<double> expected{3.0, -4.0, 1.0, 6.0, 0.0, 0.0, -0.5};
    for (std::size_t j = 0; j < 7; ++j) {
      CHECK(table.effects[j].label == labels[j]);
      CHECK(table.effects[j].value == Approx(expected[j]).margin(kExact));
    }
  }
  // effect = mean at +1 minus mean at -1, straight from the definition.
  const Eigen::VectorXd j = column(plan, "J");
  const double plus = (j.array() > 0).select(y.array(), 0.0).sum() / 4.0;
  const double minus = (j.array() < 0).select(y.array(), 0.0).sum() / 4.0;
  CHECK(yates_effects(plan, y).effects[0].value == Approx(plus - minus).margin(kExact));
  CHECK(std::string(kEffectDefinition).find("2 x") != std::string::npos);
}

TEST_CASE("effects of a 2^(4-1) are those of the alias-chain leaders", "[doe][effects]") {
  for (const char* generator : {"D=ABC", "D=-ABC"}) {
    const FractionalPlan plan(two_level_factors({"A", "B", "C", "D"}), {generator});
    // y = 5 + 2 A + B - 1.5 D + 0.75 A B; A:B is estimated as the chain A:B = C:D.
    const Eigen::VectorXd y = 5.0 + 2.0 * column(plan, "A").array() +
                              column(plan, "B").array() - 1.5 * column(plan, "D").array() +
                              0.75 * column(plan, "A:B").array();
    const EffectTable yates = yates_effects(plan, y);
    const std::vector<double> expected{4.0, 2.0, 1.5, 0.0, 0.0, 0.0, -3.0};
    REQUIRE(yates.effects.size() == 7);
    CHECK(yates.effects[6].label == "D");
    for (std::size_t j = 0; j < 7; ++j) {
      CHECK(yates.effects[j].value == Approx(expected[j]).margin(kExact));
    }
    check_agree(yates, least_squares_effects(plan, y));
  }
}

TEST_CASE("Yates' algorithm agrees with least squares on random responses", "[doe][effects]") {
  const FractionalPlan full(two_level_factors({"A", "B", "C", "D", "E"}));
  check_agree(yates_effects(full, random_response(32, 1)),
              least_squares_effects(full, random_response(32, 1)));
  const FractionalPlan fraction(two_level_factors({"A", "B", "C", "D", "E", "F", "G"}),
                                {"E=ABC", "F=-BCD", "G=ACD"});
  const Eigen::VectorXd y = random_response(16, 2);
  check_agree(yates_effects(fraction, y), least_squares_effects(fraction, y));
  CHECK(yates_effects(fraction, y).values().size() == 15);
}

TEST_CASE("effects reject a response of the wrong length", "[doe][effects]") {
  const FractionalPlan plan(two_level_factors({"A", "B", "C", "D"}), {"D=ABC"});
  REQUIRE_THROWS_WITH(yates_effects(plan, Eigen::VectorXd::Zero(7)),
                      "response vector has 7 entries; the plan has 8 runs");
  REQUIRE_THROWS_WITH(least_squares_effects(plan, Eigen::VectorXd::Zero(16)),
                      "response vector has 16 entries; the plan has 8 runs");
  Eigen::VectorXd y = Eigen::VectorXd::Zero(8);
  y(3) = std::nan("");
  REQUIRE_THROWS_WITH(yates_effects(plan, y), "response of run 3 = nan is not finite");
}

}  // namespace
}  // namespace cdpr::doe
