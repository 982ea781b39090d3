// `cdpr study paper --quick`: every study runs, the report's numbers are the computation's,
// and the paper's claims we reproduce hold at reduced resolution.
#include <catch2/catch.hpp>
#include <fmt/format.h>
#include <fmt/ranges.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

#include "app/run_cli.hpp"
#include "tests/figure_text.hpp"
#include "tests/sanitized.hpp"
#include "tests/temp_dir.hpp"

using Catch::Matchers::Contains;

TEST_CASE("cdpr study paper --quick writes the report and every study", "[paper]") {
  const cdpr::test::TempDir dir;
  const std::string out_dir = dir.file("paper");
  std::ostringstream out, err;
  // The claims on the paper's definition of the index, the grid mean: by the fast rule (the
  // study's default) the D_SR slope claim sits on its 10 % tolerance (docs/performance.md).
  // Under the sanitizers (tests/sanitized.hpp) the index takes N = 216 instead of --quick's 8000.
  std::vector<std::string> args = {"study", "paper", "--quick", "--index-rule", "grid", "--quiet", "--no-volume-csv", "--out", out_dir};
  if (cdpr::test::kSanitized) args.insert(args.end(), {"--points", "216"});
  const int code = cdpr::app::run_cli(args, out, err);
  INFO(err.str());
  REQUIRE(code == 0);
  std::ifstream report_file(out_dir + "/report.md");
  REQUIRE(report_file);
  std::stringstream report;
  report << report_file.rdbuf();
  for (const char* section : {"## §3", "## §4.1-4.2", "## §4.3", "## §5", "## The paper's claims"}) {
    CHECK_THAT(report.str(), Contains(section));
  }
  const auto summary = nlohmann::json::parse(std::ifstream(out_dir + "/summary.json"));
  CHECK(summary["settings"]["index"]["points"] == (cdpr::test::kSanitized ? 216 : 8000));
  // The report's rows carry the numbers of the run, not constants: RW_C and the slopes.
  CHECK_THAT(report.str(), Contains(fmt::format("| RW_C volume | {:.2f} m³ |", summary["doe"]["rw_c"]["volume"].get<double>())));
  CHECK_THAT(report.str(), Contains(fmt::format("| D_DR slope (best r_p for each h) | {:.3f}  |",
                                                summary["optimum"]["lines"]["dr"]["slope_per_h"].get<double>())));
  CHECK(summary["doe"]["rw_c"]["volume"] == nlohmann::json::parse(std::ifstream(out_dir + "/doe/summary.json"))["rw_c"]["volume"]);
  std::size_t asserted = 0;
  for (const auto& c : summary["claims"]) {
    INFO(c["check"].get<std::string>() << ": " << c["detail"].get<std::string>());
    if (!c["asserted"].get<bool>()) {
      CHECK_FALSE(c["differs"].get<std::string>().empty());
      CHECK_THAT(report.str(), Contains(c["differs"].get<std::string>()));
      continue;
    }
    ++asserted;
    CHECK(c["holds"].get<bool>());
  }
  CHECK(asserted > 20);
  const std::vector<std::string> clipped = cdpr::test::clipped_figure_texts(out_dir);
  INFO(fmt::format("{}", fmt::join(clipped, "\n")));
  CHECK(clipped.empty());  // no figure's title or label runs off its canvas (Fig. 17's did)
  for (const char* figure : {"section3/cdpr4_dr/plane/plane_error.gp", "doe/fig16_effects.gp", "optimum/fig17_sr.gp",
                             "young/fig18.gp", "young/fig19_dr.gp", "section3/fig14_rv_curves.gp"}) {
    CHECK(std::filesystem::exists(out_dir + "/" + figure));
  }
  CHECK_FALSE(std::filesystem::exists(out_dir + "/section3/cdpr4_sr/volume/volume.csv"));
  CHECK_FALSE(std::filesystem::exists(out_dir + "/.checkpoint"));
}
