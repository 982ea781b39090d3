// The `cdpr` command line driven in-process, like a user would.
#include <catch2/catch.hpp>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "studies/cli/run_cli.hpp"

using Catch::Matchers::Contains;

namespace {

struct Run {
  int code;
  std::string out, err;
};

Run run_cdpr(const std::vector<std::string>& args) {
  std::ostringstream out, err;
  const int code = cdpr::cli::run_cli(args, out, err);
  return {code, out.str(), err.str()};
}

}  // namespace

TEST_CASE("cdpr point --json follows the schema and MODEL.md §7", "[cli]") {
  const Run run = run_cdpr({"point", "--robot", "cdpr4", "--joint", "sr", "--at", "0.5,-0.3,1.0",
                        "--json"});
  REQUIRE(run.code == 0);
  const auto doc = nlohmann::json::parse(run.out);
  CHECK(doc["feasible"] == true);
  CHECK(doc["set"] == nlohmann::json::array({2, 3, 4}));
  CHECK(doc["error"].get<double>() == Approx(0.112013).margin(1e-5));
  CHECK(doc["p"][2].get<double>() == Approx(1.109810).margin(1e-5));
  CHECK(doc["tensions"][0].get<double>() == Approx(2032.5).margin(0.5));
  REQUIRE(doc["candidates"].size() == 2);
  for (const auto& c : doc["candidates"]) {
    for (const char* key : {"set", "status", "feasible", "p", "error", "tensions", "iterations"}) {
      CHECK(c.contains(key));
    }
  }
  CHECK(doc["p_des"] == nlohmann::json::array({0.5, -0.3, 1.0}));
}

TEST_CASE("cdpr point: negative coordinates as users type them", "[cli]") {
  const Run spaced = run_cdpr({"point", "--at", "-1.2,0.5,2", "--json"});
  const Run joined = run_cdpr({"point", "--at=-1.2,0.5,2", "--json"});
  REQUIRE(spaced.code == 0);
  REQUIRE(joined.code == 0);
  CHECK(spaced.out == joined.out);
  CHECK(nlohmann::json::parse(spaced.out)["p_des"][0] == -1.2);
}

TEST_CASE("cdpr point: no feasible set gives nulls, not a crash", "[cli]") {
  const Run run = run_cdpr({"point", "--at", "0,-2.4,4.95", "--json"});
  REQUIRE(run.code == 0);
  const auto doc = nlohmann::json::parse(run.out);
  CHECK(doc["feasible"] == false);
  CHECK(doc["p"].is_null());
  CHECK(doc["error"].is_null());
  CHECK(doc["set"].is_null());
}

TEST_CASE("cdpr point: human-readable output names the set and error", "[cli]") {
  const Run run = run_cdpr({"point", "--robot", "cdpr3", "--joint", "dr", "--at", "0.3,0.2,2.5"});
  REQUIRE(run.code == 0);
  CHECK_THAT(run.out, Contains("set            A123") && Contains("59.750 mm"));
}

TEST_CASE("cdpr: bad input is rejected with a clear message and a non-zero exit", "[cli]") {
  struct Case {
    std::vector<std::string> args;
    std::string message;
  };
  const std::string file = "cli_test_bad_robot.json";
  std::ofstream(file) << "{ \"name\": \"x\", \"pulleys\": [[0,0,1]] ";
  const std::vector<Case> cases = {
      {{"point", "--at", "0,0,1", "--joint", "sr", "--h", "0.03", "--rp", "0.05"},
       "lever arm h = 0.03 m must be at least the radius r_p = 0.05 m"},
      {{"point", "--at", "0,0,1", "--rp", "0"}, "r_p = 0 must be finite and > 0"},
      {{"point", "--at", "0,0,1", "--rp", "-0.01"}, "r_p = -0.01 must be finite and > 0"},
      {{"point", "--at", "0,0,1", "--E", "0"}, "young_modulus = 0 must be finite and > 0"},
      {{"point", "--at", "nan,0,1"}, "non-finite coordinate"},
      {{"point", "--at", "0,0,7"}, "z = 7 m is outside the frame"},
      {{"point", "--at", "9,0,1"}, "outside the top view"},
      {{"point", "--at", "1,2"}, "must be 3 comma-separated numbers"},
      {{"point", "--at", "1,2,3,4"}, "must be 3 comma-separated numbers"},
      {{"point", "--at", "1,2,"}, "\"\" is not a number"},
      {{"study", "doe", "--h", "0.12"}, "--h is not used here"},
      {{"study", "section3", "--joint", "dr"}, "--joint is not used here"},
      {{"study", "young", "--sr-star", "0.1x,0.03"}, "\"0.1x\" is not a number"},
      {{"study", "young", "--dr-star", "0.1,0.03,9"}, "must be 2 comma-separated numbers"},
      {{"study", "plane", "--z", "9", "--out", "test_out/bad_plane"}, "plane z = 9 m is outside the frame"},
      {{"point", "--at", "1,x,2"}, "\"x\" is not a number"},
      {{"point", "--at", "0,0,1", "--robot", file}, "malformed JSON"},
      {{"point", "--at", "0,0,1", "--robot", "nope.json"}, "cannot read robot file"},
      {{"point", "--at", "0,0,1", "--joint", "ball"}, "joint \"ball\" is not one of"},
      {{"point", "--at", "0,0,1", "--solver", "magic"}, "solver \"magic\" is not one of"},
      {{"point", "--at", "0,0,1", "--frobnicate"}, "frobnicate"},
      {{"point"}, "--at is required"},
      {{"launch"}, "launch"},
  };
  for (const Case& c : cases) {
    INFO("cdpr " << Catch::Detail::stringify(c.args));
    const Run run = run_cdpr(c.args);
    CHECK(run.code != 0);
    CHECK_THAT(run.err + run.out, Contains(c.message));
  }
}

TEST_CASE("cdpr bench solver --json reports the benchmark fields", "[cli]") {
  const Run run =
      run_cdpr({"bench", "solver", "--points", "5", "--min-seconds", "0.001", "--json"});
  REQUIRE(run.code == 0);
  const auto doc = nlohmann::json::parse(run.out);
  for (const char* key : {"igm_e_ns", "solve_newton_ns", "solve_paper_ns", "newton_over_igm_e",
                          "paper_over_newton", "threads", "points"}) {
    CHECK(doc.contains(key));
  }
  CHECK(doc["max_pose_gap_m"].get<double>() < 2e-5);
}

TEST_CASE("cdpr study: each subcommand writes to its own default folder", "[cli]") {
  std::filesystem::remove_all("out/path");
  const Run run = run_cdpr({"study", "path", "--quiet"});
  REQUIRE(run.code == 0);
  CHECK(std::filesystem::exists("out/path/summary.json"));
  CHECK(std::filesystem::exists("out/path/path.csv"));
  CHECK_FALSE(std::filesystem::exists("out/path/.checkpoint"));
  CHECK_THAT(run.out, Contains("wrote out/path"));
}
