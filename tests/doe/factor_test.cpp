#include "doe/factor.hpp"

#include <stdexcept>

#include <catch2/catch.hpp>

namespace cdpr::doe {
namespace {

TEST_CASE("two-level factors are coded -1 and +1", "[doe][factor]") {
  const Factor j = Factor::numeric("J", {0.01, 0.03});
  CHECK(j.name() == "J");
  CHECK(j.level_count() == 2);
  CHECK(j.is_numeric());
  CHECK(j.value(1) == 0.03);
  CHECK(j.label(0) == "0.01");
  CHECK(j.coded(0) == -1.0);
  CHECK(j.coded(1) == 1.0);
  const auto coded = two_level_factors({"A", "B"});
  REQUIRE(coded.size() == 2);
  CHECK(coded[1].name() == "B");
  CHECK(coded[1].value(0) == -1.0);
  CHECK(coded[1].value(1) == 1.0);
}

TEST_CASE("categorical and multi-level factors are coded evenly in [-1, 1]", "[doe][factor]") {
  const Factor joint = Factor::categorical("joint", {"none", "SR", "DR"});
  CHECK_FALSE(joint.is_numeric());
  CHECK(joint.label(2) == "DR");
  CHECK(joint.coded(0) == -1.0);
  CHECK(joint.coded(1) == 0.0);
  CHECK(joint.coded(2) == 1.0);
  const Factor r = Factor::numeric("r_p", {0.0, 0.01, 0.02, 0.05, 0.1});
  CHECK(r.coded(1) == -0.5);
  CHECK(r.coded(4) == 1.0);
  REQUIRE_THROWS_WITH(joint.value(0), "factor 'joint' is categorical and has no numeric value");
  REQUIRE_THROWS_WITH(joint.coded(3), "factor 'joint' level index 3 must be below the level count 3");
}

TEST_CASE("bad factors are rejected with the value and the limit", "[doe][factor]") {
  REQUIRE_THROWS_AS(Factor::numeric("J", {1.0}), std::invalid_argument);
  REQUIRE_THROWS_WITH(Factor::numeric("J", {1.0}),
                      "factor 'J' has 1 level(s); at least 2 are required");
  REQUIRE_THROWS_WITH(Factor::categorical("m", {}),
                      "factor 'm' has 0 level(s); at least 2 are required");
  REQUIRE_THROWS_WITH(Factor::numeric("J", {1.0, 2.0, 1.0}),
                      "factor 'J' repeats level 1; levels must be distinct");
  REQUIRE_THROWS_WITH(Factor::categorical("m", {"a", "a"}),
                      "factor 'm' repeats level 'a'; levels must be distinct");
  REQUIRE_THROWS_WITH(
      Factor::numeric("J:h", {1.0, 2.0}),
      "factor name 'J:h' must be non-empty and contain no whitespace or any of ':=+-'");
  REQUIRE_THROWS_WITH(two_level_factors({"A", ""}),
                      "factor name '' must be non-empty and contain no whitespace or any of ':=+-'");
}

}  // namespace
}  // namespace cdpr::doe
