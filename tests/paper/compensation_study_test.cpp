// `cdpr study compensation` at small resolution: the exact model leaves nothing, the table
// little, the E band millimetres below the standard controller's index, and bad settings
// refused before any work.
#include <catch2/catch.hpp>

#include <cmath>
#include <filesystem>
#include <vector>

#include "paper/compensation_study.hpp"
#include "tests/temp_dir.hpp"

using namespace cdpr;
using Catch::Matchers::Contains;

TEST_CASE("Compensation study: exact, table and E band against the standard index on ten pulleys", "[paper][compensation]") {
  const test::TempDir dir;
  studies::StudyContext ctx;
  ctx.robot = core::preset_robot("cdpr4");
  ctx.options.model.strict = true;
  ctx.out_dir = dir.path().string();
  paper::CompensationSettings settings;
  settings.points = 216;
  settings.table_spacing = 0.3;
  settings.truth_samples = 4;
  settings.calibration_candidates = 200;
  const paper::CompensationStudyResult result = paper::run_compensation_study(ctx, settings);
  const paper::CompensationRobot& r = result.cdpr4;
  REQUIRE(r.cases.size() == 10);
  CHECK(r.cases[0].label == "SR* (Table 3)");
  REQUIRE(result.cogiro.cases.size() == 5);
  std::vector<paper::CompensationCase> cases = r.cases;
  cases.insert(cases.end(), result.cogiro.cases.begin(), result.cogiro.cases.end());
  for (const paper::CompensationCase& c : cases) {
    INFO(c.label);
    CHECK(c.standard > 0.01);
    CHECK(c.exact.mean_error <= 1e-9);
    CHECK(c.exact.failures < c.exact.pairs / 4);
    // Interpolating a 0.3 m table costs well under a millimetre; not knowing E costs millimetres.
    CHECK(c.table.mean_error < 1e-3);
    CHECK(c.band.mean_error > 1e-3);
    CHECK(c.band.mean_error < c.standard);
    // The band's mean lies between 0 (E right) and its ends' errors.
    CHECK(c.band.mean_error < std::max(c.e_min.mean_error, c.e_max.mean_error));
    CHECK(c.band.pairs == 4 * c.exact.pairs);
    // A 30-pose designed calibration at 0.1 mm leaves a fraction of a millimetre: less than E's band.
    CHECK(c.calibrated.mean_error > 0.0);
    CHECK(c.calibrated.mean_error < 1e-3);
    CHECK(c.calibrated.mean_error < c.band.mean_error);
    CHECK(c.calibrated.pairs == 4 * c.exact.pairs);
  }
  // CoGiRo's platform tilts under the standard command; the orientation index is there.
  CHECK(result.cogiro.cases[0].standard_orientation > 1e-4);
  const nlohmann::json summary = paper::compensation_summary_json(result);
  CHECK(summary["cdpr4"]["cases"].size() == 10);
  CHECK(summary["cogiro"]["cases"].size() == 5);
  CHECK(summary["cdpr4"]["best_under_E_band"] == r.cases[r.best_under_band].label);
  CHECK(summary["cdpr4"]["cases"][0].contains("compensated_E_min"));
  CHECK(summary["cogiro"]["cases"][0].contains("compensated_designed_calibration"));
  CHECK_THAT(paper::compensation_report_markdown(result),
             Contains("| SR* (Table 3) |") && Contains("## CoGiRo") && Contains("Smallest index under the E band"));
  paper::write_compensation_figures(dir.path().string(), result);
  CHECK(std::filesystem::exists(dir.file("indices_cdpr4.dat")));
  CHECK(std::filesystem::exists(dir.file("indices_cogiro.dat")));
}

TEST_CASE("Compensation study: bad settings are refused before any work", "[paper][compensation]") {
  studies::StudyContext ctx;
  ctx.robot = core::preset_robot("cdpr4");
  paper::CompensationSettings settings;
  settings.table_spacing = 0.0;
  CHECK_THROWS_WITH(paper::validate(ctx, settings), Contains("--table-spacing = 0 m must be > 0"));
  settings.table_spacing = 0.001;
  ctx.memory_budget = 1e6;
  CHECK_THROWS_WITH(paper::validate(ctx, settings), Contains("the correction table has") && Contains("--max-memory"));
  settings.table_spacing = 0.1;
  settings.truth_samples = 1;
  CHECK_THROWS_WITH(paper::validate(ctx, settings), Contains("--truth-samples = 1 must be at least 2"));
}
