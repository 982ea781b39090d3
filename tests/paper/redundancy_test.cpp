// The redundancy study: both cable models on the four pulleys, at small resolution.
#include <catch2/catch.hpp>

#include <cmath>
#include <filesystem>

#include "paper/redundancy_study.hpp"
#include "tests/temp_dir.hpp"

using namespace cdpr;

TEST_CASE("Redundancy: all cables move the centre of the plane up for SR, down for DR", "[paper][all_cables]") {
  const test::TempDir dir;
  studies::StudyContext ctx;
  ctx.robot = core::preset_robot("cdpr4");
  ctx.out_dir = dir.path().string();
  paper::RedundancySettings settings;
  settings.plane_n = 5;  // odd: the centre is a node
  settings.cell = 0.5;
  settings.index.points = 27;
  const paper::RedundancyResult r = paper::run_redundancy(ctx, settings);
  REQUIRE(r.cases.size() == 4);
  for (const paper::RedundancyCase& c : r.cases) {
    INFO(c.label);
    CHECK(std::isfinite(c.best3.index));
    CHECK(std::isfinite(c.all.index));
    CHECK(c.all.index != c.best3.index);
    CHECK(c.all.taut.size() == 5);
    CHECK(c.best3.taut == std::vector<std::size_t>(5, 0));  // best3 records are not all-cable ones
  }
  // The Table 1 pulleys at (0, 0, 2.5): four taut cables, more than 1 cm from best3, opposite ways.
  const double sr = r.cases[0].all.centre_error - r.cases[0].best3.centre_error;
  const double dr = r.cases[1].all.centre_error - r.cases[1].best3.centre_error;
  CHECK(sr > 0.01);
  CHECK(dr < -0.01);
  CHECK(paper::redundancy_summary_json(r)["cases"].size() == 4);
  CHECK(paper::redundancy_report_markdown(r).find("DR* (Table 3)") != std::string::npos);
  CHECK(r.cases[0].all.taut_map.size() == 25);
  CHECK(r.cases[0].all.taut_map[12] == 4);  // the centre: four taut cables
  paper::write_redundancy_figures(dir.path().string(), r);
  CHECK(std::filesystem::exists(dir.file("taut_1.dat")));
  settings.index.rule = studies::IndexRule::kSurrogate;
  CHECK_NOTHROW(paper::validate(ctx, settings));  // the fast index takes every cable too
}
