// `cdpr study conventions` at a tiny resolution (also of the section-3 studies, which took
// most of its time): every combination ranked, written and resumable; the optimum follows
// the locus it is asked to.
#include <catch2/catch.hpp>

#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "app/run_cli.hpp"
#include "engine/stage_cache.hpp"
#include "paper/conventions.hpp"
#include "tests/temp_dir.hpp"

using Catch::Matchers::Contains;

TEST_CASE("Conventions study: every combination ranked, the claims never reproduced named", "[paper][conventions]") {
  const cdpr::test::TempDir dir;
  const std::string out = dir.file("conventions");
  const std::vector<std::string> args = {"study", "conventions", "--quiet", "--out", out, "--points", "8",
                                         "--rw-spacing", "0.5", "--n-map", "3", "--n-e", "2", "--winch-heights", "0",
                                         "--plane-n", "5", "--path-spacing", "0.1", "--volume-spacing", "0.5"};
  std::ostringstream log, err;
  REQUIRE(cdpr::app::run_cli(args, log, err) == 0);
  const auto summary = nlohmann::json::parse(std::ifstream(out + "/summary.json"));
  const auto& rows = summary["combinations"];
  REQUIRE(rows.size() == 24);  // 2 lower bounds x 2 checks x 3 shapes x 1 winch height x 2 loci
  for (std::size_t i = 1; i < rows.size(); ++i) {
    CHECK(rows[i - 1]["distance"].get<double>() <= rows[i]["distance"].get<double>());
    CHECK(rows[i]["rank"] == i + 1);
  }
  for (const char* key : {"best", "best_physically_sound", "best_within_contract", "effects", "claims_never_reproduced"}) {
    CHECK(summary.contains(key));
  }
  CHECK(summary["best_physically_sound"]["settings"]["physically_sound"] == true);
  std::ifstream csv(out + "/conventions.csv");
  std::size_t lines = 0;
  for (std::string line; std::getline(csv, line);) ++lines;
  CHECK(lines == rows.size() + 1);
  std::stringstream report;
  report << std::ifstream(out + "/report.md").rdbuf();
  CHECK_THAT(report.str(), Contains("## What each choice moves") && Contains("no combination reproduces"));

}

TEST_CASE("Conventions study: a resumed run reads every combination back without solving", "[paper][conventions]") {
  const cdpr::test::TempDir dir;
  cdpr::studies::StudyContext ctx;
  ctx.robot = cdpr::core::preset_robot("cdpr4");
  ctx.out_dir = dir.path().string();
  ctx.stages = std::make_shared<cdpr::engine::StageCache>(dir.file("stages.json"), false);
  cdpr::paper::ConventionsSettings settings;
  settings.index.points = 8;
  settings.rw_spacing = 0.5;
  settings.n_map = 3;
  settings.n_e = 2;
  settings.winch_heights = {0.0};
  settings.plane_n = 5;
  settings.path_spacing = 0.1;
  settings.volume_spacing = 0.5;
  const cdpr::paper::ConventionsResult first = cdpr::paper::run_conventions(ctx, settings);
  ctx.stages = std::make_shared<cdpr::engine::StageCache>(dir.file("stages.json"), true);
  cdpr::engine::EngineReport report;
  ctx.engine.report = &report;
  const cdpr::paper::ConventionsResult again = cdpr::paper::run_conventions(ctx, settings);
  CHECK(report.evaluated == 0);
  REQUIRE(again.rows.size() == first.rows.size());
  for (std::size_t i = 0; i < first.rows.size(); ++i) {
    CHECK(again.rows[i].distance == first.rows[i].distance);
    CHECK(again.rows[i].convention.label() == first.rows[i].convention.label());
  }
}

TEST_CASE("Conventions study: refuses the model flags it sets itself", "[paper][conventions]") {
  const cdpr::test::TempDir dir;
  std::ostringstream log, err;
  CHECK(cdpr::app::run_cli({"study", "conventions", "--strict", "--out", dir.file("c")}, log, err) != 0);
  CHECK_THAT(err.str(), Contains("--strict is not used here"));
  CHECK(cdpr::app::run_cli({"study", "conventions", "--winch-heights", "5", "--out", dir.file("c")}, log, err) != 0);
  CHECK_THAT(err.str(), Contains("--winch-heights: 5 m must be in [0, 5) m"));
}

TEST_CASE("Optimum: the search follows the locus it is asked to, and reports both", "[paper][conventions]") {
  const cdpr::test::TempDir dir;
  cdpr::studies::StudyContext ctx;
  ctx.robot = cdpr::core::preset_robot("cdpr4");
  ctx.out_dir = dir.path().string();
  cdpr::paper::OptimumSettings settings;
  settings.index.points = 8;
  settings.rw_max.spacing = 0.5;
  settings.n_rp = settings.n_h = 8;
  std::size_t lines = 0;
  for (cdpr::paper::Locus locus : {cdpr::paper::Locus::kPerRp, cdpr::paper::Locus::kPerH}) {
    settings.locus = locus;
    const cdpr::paper::OptimumResult result = cdpr::paper::run_optimum(ctx, settings);
    for (const cdpr::paper::JointOptimum& j : result.joints) {
      const auto& followed = locus == cdpr::paper::Locus::kPerRp ? j.per_r_p.line : j.per_h.line;
      CHECK(j.line.has_value() == followed.has_value());
      if (j.line && followed) CHECK(j.line->slope == followed->slope);
      lines += followed.has_value();
      CHECK(j.locus == locus);
      // Each locus holds one minimum per line of the map along the axis it minimises over.
      CHECK(j.per_r_p.locus.over == cdpr::sensitivity::MinimizeOver::kY);
      CHECK(j.per_h.locus.over == cdpr::sensitivity::MinimizeOver::kX);
    }
  }
  CHECK(lines >= 3);  // the check above compared real lines
  CHECK(cdpr::paper::parse_locus("per_h") == cdpr::paper::Locus::kPerH);
  CHECK_THROWS_WITH(cdpr::paper::parse_locus("diagonal"), Contains("is not one of per_r_p, per_h"));
}
