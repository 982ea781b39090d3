#include "doe/factorial_plan.hpp"

#include <set>
#include <vector>

#include <catch2/catch.hpp>

namespace cdpr::doe {
namespace {

TEST_CASE("two-level full factorial is in Yates order", "[doe][factorial_plan]") {
  const FactorialPlan plan = full_factorial(two_level_factors({"A", "B", "C"}));
  REQUIRE(plan.run_count() == 8);
  const Eigen::MatrixXd x = plan.coded();
  // Yates order: (1) a b ab c ac bc abc.
  Eigen::MatrixXd expected(8, 3);
  expected << -1, -1, -1, 1, -1, -1, -1, 1, -1, 1, 1, -1, -1, -1, 1, 1, -1, 1, -1, 1, 1, 1, 1, 1;
  CHECK(x == expected);
}

TEST_CASE("mixed-level full factorial: size and standard order", "[doe][factorial_plan]") {
  const FactorialPlan plan = full_factorial({Factor::categorical("joint", {"none", "SR", "DR"}),
                                             Factor::numeric("h", {0.0, 0.05}),
                                             Factor::numeric("r_p", {0.0, 0.01, 0.02, 0.04})});
  REQUIRE(plan.run_count() == 3 * 2 * 4);
  REQUIRE(plan.factor_count() == 3);
  const Eigen::MatrixXi& levels = plan.level_indices();
  // First factor fastest, last slowest.
  CHECK(levels.row(0) == Eigen::RowVector3i(0, 0, 0));
  CHECK(levels.row(1) == Eigen::RowVector3i(1, 0, 0));
  CHECK(levels.row(2) == Eigen::RowVector3i(2, 0, 0));
  CHECK(levels.row(3) == Eigen::RowVector3i(0, 1, 0));
  CHECK(levels.row(6) == Eigen::RowVector3i(0, 0, 1));
  CHECK(levels.row(23) == Eigen::RowVector3i(2, 1, 3));
  for (Eigen::Index r = 0; r < levels.rows(); ++r) {
    const int rank = levels(r, 0) + 3 * (levels(r, 1) + 2 * levels(r, 2));
    CHECK(rank == r);  // every combination exactly once, in mixed-radix order
  }
  CHECK(plan.label(4, 0) == "SR");
  CHECK(plan.value(23, 2) == 0.04);
  CHECK(plan.coded()(7, 0) == 0.0);
  CHECK(plan.factor_index("r_p") == 2);
  REQUIRE_THROWS_WITH(plan.value(0, 0), "factor 'joint' is categorical and has no numeric value");
  REQUIRE_THROWS_WITH(plan.level_index(24, 0), "run 24 must be below the run count 24");
  REQUIRE_THROWS_WITH(plan.factor_index("T"), "plan has no factor named 'T'");
}

TEST_CASE("bad plans are rejected", "[doe][factorial_plan]") {
  REQUIRE_THROWS_WITH(full_factorial({}), "a plan needs at least one factor, got 0");
  REQUIRE_THROWS_WITH(full_factorial(two_level_factors({"A", "B", "A"})),
                      "factor name 'A' is used twice; names must be unique");
  REQUIRE_THROWS_WITH(full_factorial(two_level_factors({"A", "B", "C", "D", "E", "F", "G", "H",
                                                        "I", "J", "K", "L", "M", "N", "O", "P",
                                                        "Q", "R", "S", "T", "U"})),
                      "full factorial plan would exceed the limit of 1048576 runs");
  Eigen::MatrixXi levels(2, 2);
  levels << 0, 1, 1, 2;
  REQUIRE_THROWS_WITH(FactorialPlan(two_level_factors({"A", "B"}), levels),
                      "run 1: level index 2 of factor 'B' must lie in [0, 1]");
  REQUIRE_THROWS_WITH(FactorialPlan(two_level_factors({"A"}), levels),
                      "level index table has 2 columns; expected one per factor, 1");
}

}  // namespace
}  // namespace cdpr::doe
