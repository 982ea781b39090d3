// `cdpr study robots` on a small folder (IPAnema 2 and a refused model, copied from
// examples/caspr) and the presets, at a coarse resolution: each robot gets the controller that
// fits it, the pretensioned controller without pulleys leaves no error, the pulleys do, and a
// robot cdpr cannot model is reported, not fatal.
#include <catch2/catch.hpp>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include "paper/robots_study.hpp"
#include "tests/figure_text.hpp"
#include "tests/temp_dir.hpp"

using namespace cdpr;

namespace {

const paper::RobotRow& row_of(const std::vector<paper::RobotRow>& rows, const std::string& name) {
  for (const paper::RobotRow& r : rows) {
    if (r.studied.name == name) return r;
  }
  FAIL("no row " << name);
  return rows.front();
}

}  // namespace

TEST_CASE("Study robots: each robot under its controller, the pulleys' error, a refused model reported",
          "[paper][robots]") {
  const test::TempDir dir;
  const std::filesystem::path caspr = dir.path() / "caspr";
  std::filesystem::create_directories(caspr);
  const std::filesystem::path source = std::filesystem::path(CDPR_SOURCE_DIR) / "examples" / "caspr";
  for (const char* file : {"IPAnema_2_bodies.xml", "IPAnema_2_cables.xml", "NIST_RoboCrane_bodies.xml", "NIST_RoboCrane_cables.xml"}) {
    std::filesystem::copy_file(source / file, caspr / file);
  }
  paper::RobotsSettings settings;
  settings.caspr_dir = caspr.string();
  settings.rw_nodes = 5;
  settings.index_points = 27;
  studies::StudyContext ctx;
  ctx.out_dir = dir.file("robots");
  std::filesystem::create_directories(ctx.out_dir);
  const std::vector<paper::RobotRow> rows = paper::run_robots(ctx, settings);
  REQUIRE(rows.size() == 5);  // two CASPR models and three presets

  const paper::RobotRow& ipanema = row_of(rows, "IPAnema_2");
  CHECK(ipanema.fully_constrained);
  CHECK(ipanema.controller == core::Controller::kPretensioned);
  REQUIRE(ipanema.rw_max);
  REQUIRE(ipanema.joints.size() == 3);
  CHECK(ipanema.joints[0].joint == core::Joint::kNone);
  CHECK(ipanema.joints[0].held == ipanema.joints[0].nodes);
  CHECK(ipanema.joints[0].position_index < 1e-9);  // the standard model is the true one: no error
  CHECK(ipanema.joints[1].position_index > 0.01);  // SR: centimetres, the pulleys' alone

  const paper::RobotRow& cdpr4 = row_of(rows, "cdpr4");
  CHECK_FALSE(cdpr4.fully_constrained);
  CHECK(cdpr4.controller == core::Controller::kStandard);
  CHECK(cdpr4.joints.at(2).position_index < cdpr4.joints.at(1).position_index);  // the paper's: DR beats SR

  const paper::RobotRow& nist = row_of(rows, "NIST_RoboCrane");
  CHECK_THAT(nist.diagnosis, Catch::Contains("not imported") && Catch::Contains("stand at one point"));

  paper::write_robots(ctx, rows, settings, 1.0);
  const nlohmann::json summary = nlohmann::json::parse(std::ifstream(ctx.out_dir + "/summary.json"));
  CHECK(summary["robots"].size() == 5);
  CHECK(std::filesystem::exists(ctx.out_dir + "/robots.csv"));
  CHECK(std::filesystem::exists(ctx.out_dir + "/report.md"));
  CHECK(test::clipped_figure_texts(ctx.out_dir).empty());
}
