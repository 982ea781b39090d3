#include "doe/effect_word.hpp"

#include <catch2/catch.hpp>

namespace cdpr::doe {
namespace {

TEST_CASE("effect labels join factor names with ':' in factor order", "[doe][effect_word]") {
  const auto factors = two_level_factors({"J", "h", "r_p"});
  CHECK(effect_label(0b001, factors) == "J");
  CHECK(effect_label(0b011, factors) == "J:h");
  CHECK(effect_label(0b110, factors) == "h:r_p");
  CHECK(effect_label(0b111, factors) == "J:h:r_p");
  CHECK(effect_label(0, factors) == "I");
  CHECK(effect_label(SignedWord{0b101, -1}, factors) == "-J:r_p");
  CHECK(effect_order(0b101) == 2);
  REQUIRE_THROWS_WITH(effect_label(0b1000, factors),
                      "effect mask 8 names a factor beyond the 3 factors of the plan");
}

}  // namespace
}  // namespace cdpr::doe
