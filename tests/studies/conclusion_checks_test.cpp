// `cdpr check` passes on the model and fails when an effect's sign is flipped on purpose.
#include <catch2/catch.hpp>

#include <sstream>

#include "studies/cli/run_cli.hpp"

using Catch::Matchers::Contains;

TEST_CASE("cdpr check passes, and fails with a flipped effect", "[studies][check]") {
  {
    std::ostringstream out, err;
    const int code = cdpr::cli::run_cli({"check", "--out", "test_out/check", "--quiet"}, out, err);
    INFO(out.str() << err.str());
    CHECK(code == 0);
    CHECK_THAT(out.str(), Contains("15 passed, 0 failed"));
  }
  {
    std::ostringstream out, err;
    const int code = cdpr::cli::run_cli(
        {"check", "--out", "test_out/check", "--quiet", "--flip-effect", "J:r_p"}, out, err);
    INFO(out.str() << err.str());
    CHECK(code != 0);
    // The magnitude is unchanged, so only what depends on the sign fails: the sign check and
    // the ranking of the tests rebuilt from the effects.
    CHECK_THAT(out.str(), Contains("[FAIL] effect J:r_p is negative") && Contains("[FAIL] tests 1 and 6 are the lowest") &&
                              Contains("[pass] |J:r_p| is the largest effect"));
    CHECK_FALSE(Contains(", 0 failed").match(out.str()));
  }
  {
    std::ostringstream out, err;
    CHECK(cdpr::cli::run_cli({"check", "--out", "test_out/check", "--flip-effect", "K"}, out, err) != 0);
    CHECK_THAT(err.str(), Contains("--flip-effect \"K\" is not an effect of the plan"));
  }
}
