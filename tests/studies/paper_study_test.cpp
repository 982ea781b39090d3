// `cdpr study paper --quick`: every study runs, the report puts our numbers beside the
// paper's, and the paper's conclusions hold at reduced resolution.
#include <catch2/catch.hpp>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "studies/cli/run_cli.hpp"

using Catch::Matchers::Contains;

TEST_CASE("cdpr study paper --quick writes the report and every study", "[studies][paper]") {
  std::filesystem::remove_all("test_out/paper");
  std::ostringstream out, err;
  const int code = cdpr::cli::run_cli({"study", "paper", "--quick", "--quiet", "--out", "test_out/paper"}, out, err);
  INFO(err.str());
  REQUIRE(code == 0);
  std::ifstream report_file("test_out/paper/report.md");
  REQUIRE(report_file);
  std::stringstream report;
  report << report_file.rdbuf();
  for (const char* section : {"## §3", "## §4.1-4.2", "## §4.3", "## §5", "## The paper's conclusions"}) {
    CHECK_THAT(report.str(), Contains(section));
  }
  CHECK_THAT(report.str(), Contains("| RW_C volume |") && Contains("80.31 m³") && Contains("| D_DR slope |"));
  const auto summary = nlohmann::json::parse(std::ifstream("test_out/paper/summary.json"));
  for (const auto& c : summary["conclusions"]) {
    INFO(c["check"].get<std::string>() << ": " << c["detail"].get<std::string>());
    CHECK(c["holds"].get<bool>());
  }
  for (const char* figure : {"section3/cdpr4_dr/plane/plane_error.gp", "doe/fig16_effects.gp", "optimum/fig17_sr.gp",
                             "young/fig18.gp", "young/fig19_dr.gp", "section3/fig14_rv_curves.gp"}) {
    CHECK(std::filesystem::exists(std::string("test_out/paper/") + figure));
  }
  CHECK_FALSE(std::filesystem::exists("test_out/paper/.checkpoint"));
  std::filesystem::remove_all("test_out/paper");
}
