// `cdpr check` passes on the model and fails when an effect's sign is flipped on purpose.
#include <catch2/catch.hpp>

#include <regex>
#include <sstream>
#include <string>
#include <vector>

#include "app/run_cli.hpp"
#include "tests/sanitized.hpp"
#include "tests/temp_dir.hpp"

using Catch::Matchers::Contains;

namespace {

// "N passed, M failed" of the check's last line.
std::pair<int, int> tally(const std::string& out) {
  std::smatch m;
  REQUIRE(std::regex_search(out, m, std::regex("(\\d+) passed, (\\d+) failed")));
  return {std::stoi(m[1]), std::stoi(m[2])};
}

// The check at its default index resolution, or at 216 grid points under the sanitizers
// (tests/sanitized.hpp), where all 20 claims hold too and the flip fails the same five.
std::vector<std::string> check_args(const std::string& out_dir) {
  std::vector<std::string> args = {"check", "--out", out_dir, "--quiet"};
  if (cdpr::test::kSanitized) args.insert(args.end(), {"--points", "216"});
  return args;
}

}  // namespace

TEST_CASE("cdpr check passes, and fails with a flipped effect", "[paper][check]") {
  const cdpr::test::TempDir dir;
  const std::string out_dir = dir.file("check");
  {
    std::ostringstream out, err;
    const int code = cdpr::app::run_cli(check_args(out_dir), out, err);
    INFO(out.str() << err.str());
    CHECK(code == 0);
    const auto [passed, failed] = tally(out.str());
    CHECK(passed >= 15);
    CHECK(failed == 0);
    // The claims we do not reproduce are listed, not asserted.
    CHECK_THAT(out.str(), Contains("Not asserted") && Contains("RW_C is the RW_max of test 6"));
  }
  {
    std::ostringstream out, err;
    std::vector<std::string> args = check_args(out_dir);
    args.insert(args.end(), {"--flip-effect", "J:r_p"});
    const int code = cdpr::app::run_cli(args, out, err);
    INFO(out.str() << err.str());
    CHECK(code == 3);
    // The magnitude is unchanged, so only what depends on the sign fails: the sign check and
    // the ranking of the tests rebuilt from the effects.
    CHECK_THAT(out.str(), Contains("[FAIL] effect J:r_p is negative") && Contains("[FAIL] tests 1 and 6 are the lowest") &&
                              Contains("[pass] |J:r_p| is the largest effect"));
    CHECK(tally(out.str()).second > 0);
  }
  {
    std::ostringstream out, err;
    CHECK(cdpr::app::run_cli({"check", "--out", out_dir, "--flip-effect", "K"}, out, err) != 0);
    CHECK_THAT(err.str(), Contains("--flip-effect \"K\" is not an effect of the plan"));
  }
}
