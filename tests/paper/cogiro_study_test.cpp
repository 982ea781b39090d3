// `cdpr study cogiro` at its quick resolution: what it writes, its plan's effects against a
// least-squares fit of the eight run values, every index against a direct global_index call,
// and the options it refuses.
#include <catch2/catch.hpp>

#include <Eigen/QR>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "app/run_cli.hpp"
#include "tests/figure_text.hpp"
#include "paper/cogiro_output.hpp"
#include "paper/paper_plan.hpp"
#include "studies/index/index_settings.hpp"
#include "tests/sanitized.hpp"
#include "tests/temp_dir.hpp"

using namespace cdpr;
using Catch::Matchers::Contains;

namespace {

// --quick; in a sanitized build (tests/sanitized.hpp) coarser still: the same assertions on
// RW_max and the volume at 1.5 m, the plane at 5 x 5, 216 index points.
paper::CogiroSettings quick() {
  paper::CogiroSettings settings;
  settings.quick = true;
  if (!test::kSanitized) return settings;
  settings = paper::resolved(settings);
  settings.quick = false;
  settings.plan.index.points = 216;
  settings.plan.rw_max.spacing = 1.5;
  settings.plane.n = 5;
  settings.volume.spacing = 1.5;
  return settings;
}

studies::StudyContext cogiro_context(const std::string& out) {
  studies::StudyContext ctx;
  ctx.robot = core::preset_robot("cogiro");
  ctx.out_dir = out;
  return ctx;
}

const test::TempDir& quick_dir() {
  static const test::TempDir dir;
  return dir;
}

std::ostringstream& quick_log() {
  static std::ostringstream log;
  return log;
}

// One quick run for every section below, written as the command writes it.
const paper::CogiroResult& quick_result() {
  static const paper::CogiroResult result = [] {
    studies::StudyContext ctx = cogiro_context(quick_dir().file("cogiro"));
    ctx.log = &quick_log();
    paper::CogiroResult r = paper::run_cogiro(ctx, quick());
    paper::write_cogiro(ctx, r, quick(), paper::cogiro_summary_json(r, quick(), 0.0));
    return r;
  }();
  return result;
}

// Effects (mean at +1 minus mean at -1) as twice the least-squares coefficients of the full
// model: a column of ones and one product of coded levels per effect, in Yates order.
Eigen::VectorXd least_squares_effects(const doe::FactorialPlan& plan, const Eigen::VectorXd& y) {
  const Eigen::MatrixXd coded = plan.coded();
  const Eigen::Index runs = coded.rows(), factors = coded.cols();
  Eigen::MatrixXd model = Eigen::MatrixXd::Ones(runs, Eigen::Index{1} << factors);
  for (Eigen::Index mask = 1; mask < model.cols(); ++mask) {
    for (Eigen::Index f = 0; f < factors; ++f) {
      if (mask & (Eigen::Index{1} << f)) model.col(mask) = model.col(mask).cwiseProduct(coded.col(f));
    }
  }
  const Eigen::VectorXd beta = model.colPivHouseholderQr().solve(y);
  return 2.0 * beta.tail(beta.size() - 1);
}

struct CliRun {
  int code;
  std::string out, err;
};

CliRun run_cdpr(const std::vector<std::string>& args) {
  std::ostringstream out, err;
  const int code = app::run_cli(args, out, err);
  return {code, out.str(), err.str()};
}

void check_effects(const paper::CogiroResult& r) {
  REQUIRE(r.plan.runs.size() == 8);
  REQUIRE(r.plan.orientation_effects.has_value());
  const doe::FactorialPlan& plan = r.experiment.plan.plan();
  Eigen::VectorXd position(8), orientation(8);
  for (Eigen::Index run = 0; run < 8; ++run) {
    position[run] = r.plan.runs[static_cast<std::size_t>(run)].index.index;
    orientation[run] = r.plan.runs[static_cast<std::size_t>(run)].index.orientation_index;
  }
  const Eigen::VectorXd lsq = least_squares_effects(plan, position), lsq_o = least_squares_effects(plan, orientation);
  REQUIRE(r.plan.effects.effects.size() == 7);
  for (std::size_t e = 0; e < 7; ++e) {
    const Eigen::Index mask = static_cast<Eigen::Index>(r.plan.effects.effects[e].mask);
    INFO(r.plan.effects.effects[e].label);
    CHECK(r.plan.effects.effects[e].value == Approx(lsq[mask - 1]).margin(1e-12));
    CHECK(r.plan.orientation_effects->effects[e].value == Approx(lsq_o[mask - 1]).margin(1e-12));
  }
  // The effect J is the DR tests' mean minus the SR tests'.
  const paper::CogiroAnswers a = paper::cogiro_answers(r);
  CHECK(r.plan.effects.effects[0].label == "J");
  CHECK(r.plan.effects.effects[0].value == Approx(a.plan_position.dr - a.plan_position.sr).margin(1e-12));
  // The ranking holds every effect, largest magnitude first.
  REQUIRE(a.position_ranking.size() == 7);
  for (std::size_t k = 1; k < 7; ++k) CHECK(std::abs(a.position_ranking[k - 1].value) >= std::abs(a.position_ranking[k].value));
}

void check_indices(const paper::CogiroResult& r) {
  const test::TempDir dir;
  const studies::StudyContext ctx = cogiro_context(dir.path().string());
  const studies::IndexSettings index = paper::resolved(quick()).plan.index;
  // Joint none: the preset with h = r_p = 0, built here rather than by the study.
  core::Robot none = core::preset_robot("cogiro");
  none.pulley = {core::Joint::kNone, 0.0, 0.0};
  const studies::GlobalIndex direct = studies::global_index(ctx.with_robot(none), r.plan.rw_c, index, "none");
  const paper::CogiroConfiguration& c = r.of(core::Joint::kNone);
  CHECK(c.index.index == direct.index);
  CHECK(c.index.orientation_index == direct.orientation_index);
  CHECK(std::isfinite(direct.orientation_index));
  // Each run of the plan, position and orientation.
  for (std::size_t run = 0; run < r.plan.runs.size(); ++run) {
    const studies::RunResult& t = r.plan.runs[run];
    core::Robot robot = core::preset_robot("cogiro");
    robot.pulley = t.robot.pulley;
    const studies::GlobalIndex g = studies::global_index(ctx.with_robot(robot), r.plan.rw_c, index, "run");
    INFO("run " << run);
    CHECK(t.index.orientation_index == g.orientation_index);
    CHECK(t.index.orientation_index_error == g.orientation_index_error);
    CHECK(t.index.index == g.index);
  }
  // RW_C is a box of the frame grid whose nodes are feasible for every run: its corners are,
  // and it is no smaller than the intersection of the eight RW_max (a box of such nodes).
  core::AxisBox meet = *r.plan.runs.front().rw_max;
  for (const studies::RunResult& t : r.plan.runs) {
    meet = core::intersect(meet, *t.rw_max);
    std::vector<core::Vec3> corners;
    for (int c = 0; c < 8; ++c) {
      corners.emplace_back(c & 1 ? r.plan.rw_c.max.x() : r.plan.rw_c.min.x(), c & 2 ? r.plan.rw_c.max.y() : r.plan.rw_c.min.y(),
                           c & 4 ? r.plan.rw_c.max.z() : r.plan.rw_c.min.z());
    }
    for (const studies::PointRecord& p : ctx.with_robot(t.robot).evaluate("corners", corners)) CHECK(p.feasible());
  }
  if (((meet.max - meet.min).array() > 0.0).all()) CHECK(r.plan.rw_c.volume() >= meet.volume());
}

void check_maps(const paper::CogiroResult& r) {
  REQUIRE(r.optimum.joints.size() == 2);
  for (const paper::JointOptimum& j : r.optimum.joints) {
    REQUIRE(j.orientation.has_value());
    std::size_t matched = 0;
    for (const paper::EvaluatedCell& cell : j.evaluated) {
      for (std::size_t i = 0; i < j.map.x.size(); ++i) {
        for (std::size_t k = 0; k < j.map.y.size(); ++k) {
          if (j.map.x[i] != cell.r_p || j.map.y[k] != cell.h) continue;
          ++matched;
          CHECK(j.map.values(static_cast<Eigen::Index>(i), static_cast<Eigen::Index>(k)) == cell.index);
          CHECK(j.orientation->map.values(static_cast<Eigen::Index>(i), static_cast<Eigen::Index>(k)) == cell.orientation_index);
        }
      }
    }
    // 3 x 3 at --quick: the cells with h >= r_p.
    CHECK(matched == 6);
  }
}

void check_outputs(const std::string& out) {
  std::ifstream in(out + "/summary.json");
  const nlohmann::json s = nlohmann::json::parse(in);
  CHECK(s["study"] == "cogiro");
  for (const char* joint : {"sr", "dr", "none"}) {
    INFO(joint);
    const nlohmann::json& c = s["configurations"][joint];
    CHECK(c["plane"].contains("orientation_error"));
    CHECK(c["volume"].contains("orientation_R_V_curve"));
    CHECK(c["rw_c_index"]["orientation_index"].is_number());
    CHECK(c["rw_c_index"]["orientation_index_error"].is_number());
    CHECK(std::filesystem::exists(out + "/" + joint + "/plane/plane_orientation_error.gp"));
  }
  CHECK(s["plan"]["effects"].size() == 7);
  CHECK(s["plan"]["orientation_effects"].size() == 7);
  // The index settings name the rule a rigid platform gets: the lattice rule and its points.
  for (const nlohmann::json& settings : {s["settings"]["index"], s["plan"]["index_settings"], s["optimum"]["index_settings"]}) {
    INFO(settings.dump());
    CHECK(settings["description"].get<std::string>().find("rank-1 lattice") != std::string::npos);
    CHECK(settings["nodes"] == studies::every_cable_lattice_points(settings["cells"].get<int>()));
    CHECK_FALSE(settings.contains("samples_per_cell"));
  }
  CHECK(s["plan"]["tests"].size() == 8);
  CHECK(s["plan"]["tests"][0]["orientation_index"].is_number());
  for (const char* answer : {"dr_beats_sr", "joint_rp_dominates", "optimal_lines"}) CHECK(s["answers"].contains(answer));
  CHECK(s["answers"]["optimal_lines"]["orientation"].contains("dr"));
  CHECK(s["optimum"]["orientation"].contains("sr"));
  for (const char* figure : {"rv_position", "rv_orientation", "plan_effects", "plan_orientation_effects",
                             "optimum/index_map_sr", "optimum/orientation_map_dr"}) {
    CHECK(std::filesystem::exists(out + "/" + figure + ".gp"));
  }
  std::ifstream report(out + "/report.md");
  const std::string text((std::istreambuf_iterator<char>(report)), std::istreambuf_iterator<char>());
  CHECK_THAT(text, Contains("## 1. Does DR still beat SR?") && Contains("## 2. Does the J x r_p interaction still dominate?") &&
                       Contains("## 3. Is there a line of minima h = k r_p per joint?"));
}

}  // namespace

// Each ctest run of a test case is a process of its own: one test case, one quick run.
TEST_CASE("CoGiRo study at --quick: effects, indices, maps and outputs", "[paper][cogiro]") {
  SECTION("the plan's effects are the least-squares effects of its eight runs") { check_effects(quick_result()); }
  SECTION("every index equals a direct global_index call on the same robot") { check_indices(quick_result()); }
  SECTION("the maps hold the position and orientation index of every cell they evaluated") { check_maps(quick_result()); }
  SECTION("it writes summary.json, report.md and the figures") {
    quick_result();
    check_outputs(quick_dir().file("cogiro"));
    const std::vector<std::string> clipped = test::clipped_figure_texts(quick_dir().file("cogiro"));
    INFO(clipped.size() << " clipped, the first: " << (clipped.empty() ? "" : clipped.front()));
    CHECK(clipped.empty());
    CHECK_THAT(quick_log().str(), Contains("1. DR beats SR?") && Contains("2. J:r_p dominates?"));
  }
}

TEST_CASE("CoGiRo study: bad options are refused with a message before any work", "[paper][cogiro]") {
  const test::TempDir dir;
  const std::string out = dir.file("cogiro");
  const std::vector<std::pair<std::vector<std::string>, std::string>> cases = {
      {{"--robot", "cdpr4"}, "--robot is not used here (the study sets the robot (CoGiRo) and its pulleys)"},
      {{"--joint", "dr"}, "--joint is not used here"},
      {{"--rp", "0.05"}, "--rp is not used here"},
      {{"--cables", "all"}, "--cables all is not used here"},
      {{"--n-rp", "2"}, "--n-rp = 2 must be at least 3"},
      {{"--z", "9"}, "plane z = 9 m is outside the frame of robot \"cogiro\""},
      {{"--orientation-limit", "-0.01"}, "--orientation-limit = -0.01 must be at least 0"},
      {{"--index-cells", "1"}, "--index-cells = 1 must be at least 2"},
      {{"--index-rule", "magic"}, "magic"},
      {{"--rw-spacing", "0"}, "--rw-spacing = 0 must be > 0"},
      // --mass and --E are taken (only the bad --n-rp is refused).
      {{"--mass", "120", "--E", "1e11", "--n-rp", "2"}, "--n-rp = 2 must be at least 3"},
  };
  for (const auto& [args, message] : cases) {
    std::vector<std::string> argv = {"study", "cogiro", "--out", out};
    argv.insert(argv.end(), args.begin(), args.end());
    const CliRun run = run_cdpr(argv);
    INFO(args.front());
    CHECK(run.code != 0);
    CHECK_THAT(run.err, Contains(message));
  }
  CHECK_FALSE(std::filesystem::exists(out + "/summary.json"));
  // A point mass is refused by the study itself.
  studies::StudyContext ctx = cogiro_context(out);
  ctx.robot = core::preset_robot("cdpr4");
  CHECK_THROWS_WITH(paper::validate(ctx, quick()), Contains("robot \"cdpr4\" is a point mass"));
}
