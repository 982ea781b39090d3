#include "doe/run_order.hpp"

#include <algorithm>
#include <numeric>

#include <catch2/catch.hpp>

namespace cdpr::doe {
namespace {

bool is_permutation_of_iota(std::vector<std::size_t> v) {
  std::sort(v.begin(), v.end());
  std::vector<std::size_t> iota(v.size());
  std::iota(iota.begin(), iota.end(), std::size_t{0});
  return v == iota;
}

TEST_CASE("randomised run order is a permutation reproducible from its seed",
          "[doe][run_order]") {
  const RunOrder a = RunOrder::randomised(64, 12345);
  const RunOrder b = RunOrder::randomised(64, 12345);
  const RunOrder c = RunOrder::randomised(64, 12346);
  CHECK(a.standard_indices() == b.standard_indices());
  CHECK(a.standard_indices() != c.standard_indices());
  CHECK(is_permutation_of_iota(a.standard_indices()));
  CHECK(is_permutation_of_iota(c.standard_indices()));
  for (std::size_t i = 0; i < a.size(); ++i) CHECK(a.position(a.standard_index(i)) == i);
}

TEST_CASE("randomised run order matches an independent mt19937_64 Fisher-Yates",
          "[doe][run_order]") {
  // Expected orders from a separate Python implementation of std::mt19937_64 (checked
  // against the standard's 10000th output 9981545732273789042) and the same shuffle:
  // for i = n-1 .. 1, j = draw mod (i+1) after rejecting draws below 2^64 mod (i+1).
  CHECK(RunOrder::randomised(10, 20240917).standard_indices() ==
        std::vector<std::size_t>{2, 4, 9, 8, 5, 6, 1, 7, 0, 3});
  CHECK(RunOrder::randomised(16, 1).standard_indices() ==
        std::vector<std::size_t>{13, 6, 5, 1, 10, 2, 7, 9, 11, 14, 3, 0, 15, 4, 12, 8});
  CHECK(RunOrder::randomised(1, 7).standard_indices() == std::vector<std::size_t>{0});
}

TEST_CASE("responses round-trip between run order and standard order", "[doe][run_order]") {
  const RunOrder order({2, 0, 3, 1});
  const Eigen::Vector4d standard(10.0, 11.0, 12.0, 13.0);
  const Eigen::VectorXd in_run_order = order.to_run_order(standard);
  CHECK(in_run_order == Eigen::Vector4d(12.0, 10.0, 13.0, 11.0));
  CHECK(order.to_standard_order(in_run_order) == standard);
  CHECK(order.position(3) == 2);
  CHECK(RunOrder::standard(3).standard_indices() == std::vector<std::size_t>{0, 1, 2});
}

TEST_CASE("bad run orders are rejected", "[doe][run_order]") {
  REQUIRE_THROWS_WITH(RunOrder::randomised(0, 1), "run order needs at least one run, got 0");
  REQUIRE_THROWS_WITH(RunOrder({0, 2, 2}), "run order entry 2 = 2 breaks the permutation of 0..2");
  REQUIRE_THROWS_WITH(RunOrder({0, 3, 1}), "run order entry 1 = 3 breaks the permutation of 0..2");
  REQUIRE_THROWS_WITH(RunOrder::standard(4).to_standard_order(Eigen::VectorXd::Zero(3)),
                      "response vector has 3 entries; the run order has 4 runs");
  REQUIRE_THROWS_WITH(RunOrder::standard(4).standard_index(4),
                      "run position 4 must be below the run count 4");
}

}  // namespace
}  // namespace cdpr::doe
