// The correction table (studies/compensation/): its grid, trilinear interpolation (exact on a
// linear field), the nodes' commands are the compensated ones, the interpolation error falls
// as the square of the spacing, the files a controller reads, and bad input refused first.
#include <catch2/catch.hpp>

#include <cmath>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>

#include "core/compensation/three_cable_compensation.hpp"
#include "core/compensation/every_cable_compensation.hpp"
#include "studies/compensation/table_output.hpp"
#include "tests/temp_dir.hpp"

using namespace cdpr;
using Catch::Matchers::Contains;

namespace {

const core::Vec3 kMin(-1.0, -1.0, 1.0), kMax(1.0, 1.0, 2.6);
const core::AxisBox kTableBox{kMin, kMax};

engine::EngineOptions quiet_engine() {
  engine::EngineOptions e;
  e.threads = 2;
  return e;
}

studies::CorrectionTable table_at(const core::Robot& robot, double spacing, int factor,
                                  const core::EvaluationOptions& options) {
  const core::GridSpec fine = studies::make_table_grid(robot, kTableBox, spacing, 4);
  return studies::build_correction_table(robot, kTableBox, studies::coarser_grid(kTableBox, fine, factor), options, quiet_engine(), 1e9);
}

}  // namespace

TEST_CASE("Correction table: the grid's nodes and spacing", "[studies][compensation]") {
  const core::Robot robot = core::preset_robot("cdpr4");
  const core::GridSpec g = studies::make_table_grid(robot, kTableBox, 0.1, 4);
  CHECK(g.n == std::array<int, 3>{21, 21, 17});
  CHECK(g.spacing.isApprox(core::Vec3(0.1, 0.1, 0.1), 1e-12));
  CHECK(g.node(g.size() - 1).isApprox(kMax, 1e-12));
  // 2 m in steps of at most 0.3 m: 7 cells of 0.2857 m; nested grids halve the cells.
  const core::GridSpec odd = studies::make_table_grid(robot, kTableBox, 0.3);
  CHECK(odd.n[0] == 8);
  CHECK(odd.spacing.x() == Approx(2.0 / 7.0));
  CHECK(studies::coarser_grid(kTableBox, g, 4).n == std::array<int, 3>{6, 6, 5});
}

TEST_CASE("Correction table: trilinear interpolation reproduces a linear field exactly", "[studies][compensation]") {
  const core::Robot robot = core::preset_robot("cdpr4");
  studies::CorrectionTable table;
  table.box = kTableBox;
  table.grid = studies::make_table_grid(robot, kTableBox, 0.25);
  table.cables = 4;
  auto field = [](const core::Vec3& p, int i) { return 0.01 * i + 0.2 * p.x() - 0.3 * p.y() + 0.05 * i * p.z(); };
  for (std::size_t n = 0; n < table.grid.size(); ++n) {
    studies::TableRecord r{};
    for (int i = 0; i < 4; ++i) r.correction[i] = field(table.grid.node(n), i);
    r.commanded = 1;
    table.records.push_back(r);
  }
  for (const core::Vec3& p : {core::Vec3(0.13, -0.71, 1.37), core::Vec3(-1.0, 1.0, 2.6), core::Vec3(0.999, 0.0, 1.01)}) {
    studies::TableRecord out;
    REQUIRE(studies::interpolate_corrections(table, p, &out));
    for (int i = 0; i < 4; ++i) CHECK(out.correction[i] == Approx(field(p, i)).margin(1e-14));
  }
  studies::TableRecord outside;
  CHECK_FALSE(studies::interpolate_corrections(table, core::Vec3(1.2, 0.0, 2.0), &outside));
  table.records[0].commanded = 0;  // a corner without a command: no interpolation in its cell
  CHECK_FALSE(studies::interpolate_corrections(table, core::Vec3(-0.99, -0.99, 1.01), &outside));
}

TEST_CASE("Correction table: the nodes hold the compensated commands", "[studies][compensation]") {
  const core::Robot robot = core::preset_robot("cdpr4");
  core::EvaluationOptions options;
  const studies::CorrectionTable table = table_at(robot, 0.5, 1, options);
  int compared = 0;
  for (std::size_t n = 0; n < table.grid.size(); ++n) {
    const core::Vec3 p = table.grid.node(n);
    const core::CompensationResult c = core::compensate_point(robot, p, options);
    const studies::TableRecord& r = table.records[n];
    REQUIRE(r.commanded == (c.feasible() ? 1 : 0));
    if (!c.feasible()) continue;
    const core::CompensatedSet& s = c.commands[static_cast<std::size_t>(c.chosen)];
    for (int k = 0; k < 3; ++k) CHECK(r.correction[s.set[k]] == s.compensated[k] - s.standard[k]);
    bool feasible = false;
    CHECK(studies::reached_error(robot, p, r, options, &feasible) <= 1e-9);
    CHECK(feasible);
    ++compared;
  }
  CHECK(compared > 50);
}

TEST_CASE("Correction table: the interpolation error falls as the square of the spacing", "[studies][compensation]") {
  const core::Robot robot = core::preset_robot("cdpr4");
  for (const core::CableModel cables : {core::CableModel::kBest3, core::CableModel::kAll}) {
    core::EvaluationOptions options;
    options.model.cables = cables;
    std::vector<studies::InterpolationError> errors;
    for (int factor : {1, 2, 4}) {
      errors.push_back(studies::measure_interpolation_error(robot, table_at(robot, 0.1, factor, options), options, 2000));
    }
    const studies::InterpolationStudy s = studies::interpolation_study(errors, 1e-4);
    INFO(core::to_string(cables));
    REQUIRE(s.orders.size() == 2);
    for (double order : s.orders) CHECK((order >= 1.8 && order <= 2.2));
    for (const studies::InterpolationError& e : errors) {
      CHECK(e.points > 60);
      CHECK(e.failed == 0);
    }
    CHECK(errors[0].max_pose_error < errors[1].max_pose_error);
    // The spacing for 0.1 mm is between the measured spacings whose errors bracket 0.1 mm.
    CHECK((s.spacing_for_target > 0.2 && s.spacing_for_target < 0.4));
  }
}

TEST_CASE("Correction table: corrections.csv, table.json and corrections.h", "[studies][compensation]") {
  const core::Robot robot = core::preset_robot("cdpr4");
  core::EvaluationOptions options;
  const studies::CorrectionTable table = table_at(robot, 0.5, 1, options);
  const studies::InterpolationStudy study =
      studies::interpolation_study({studies::measure_interpolation_error(robot, table, options, 100)}, 1e-4);
  const test::TempDir dir;
  studies::write_correction_table(dir.file("table"), robot, options, table, study);
  std::ifstream csv(dir.file("table/corrections.csv"));
  std::string line;
  std::getline(csv, line);
  CHECK(line == "x,y,z,commanded,set,dl_1,dl_2,dl_3,dl_4,t_1,t_2,t_3,t_4");
  std::size_t rows = 0;
  while (std::getline(csv, line)) ++rows;
  CHECK(rows == table.grid.size());
  std::ifstream json_file(dir.file("table/table.json"));
  const auto header = nlohmann::json::parse(json_file);
  CHECK(header["grid"]["nodes"] == nlohmann::json(table.grid.n));
  CHECK(header["cables"] == 4);
  CHECK(header["model"]["robot"]["name"] == "cdpr4");
  CHECK(header["interpolation"]["errors"].size() == 1);
  std::ifstream c_header(dir.file("table/corrections.h"));
  const std::string text((std::istreambuf_iterator<char>(c_header)), std::istreambuf_iterator<char>());
  CHECK_THAT(text, Contains("#define CDPR_TABLE_NX 5") && Contains("static const double cdpr_corrections[CDPR_TABLE_NZ]"));
}

TEST_CASE("Correction table: a box outside the frame, a bad spacing or too much memory refused first",
          "[studies][compensation]") {
  const core::Robot robot = core::preset_robot("cdpr4");
  CHECK_THROWS_WITH(studies::make_table_grid(robot, {kMin, core::Vec3(9.0, 1.0, 2.0)}, 0.1),
                    Contains("corner (9, -1, 1) m is outside the frame") && Contains("outside the top view"));
  CHECK_THROWS_WITH(studies::make_table_grid(robot, {kMax, kMin}, 0.1), Contains("MIN < MAX"));
  CHECK_THROWS_WITH(studies::make_table_grid(robot, kTableBox, 0.0), Contains("--grid 0 m"));
  CHECK_THROWS_WITH(studies::make_table_grid(robot, kTableBox, 2.0), Contains("at most the box's smallest side, 1.6 m"));
  const core::GridSpec g = studies::make_table_grid(robot, kTableBox, 0.1);
  CHECK_THROWS_WITH(studies::build_correction_table(robot, kTableBox, g, {}, quiet_engine(), 1000.0),
                    Contains("the correction table has 7497 points") && Contains("--max-memory"));
}
