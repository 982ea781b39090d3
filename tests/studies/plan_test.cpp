// Plans from files: the example plans run; the paper's plan is `cdpr study doe` bit for bit;
// a new factor, response and fractional design need no C++; a broken plan gets a located
// message and no run; a changed plan is not mixed with its checkpoint.
#include <catch2/catch.hpp>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "app/run_cli.hpp"
#include "paper/doe_study.hpp"
#include "studies/plan/plan_file.hpp"
#include "studies/plan/plan_run.hpp"
#include "tests/sanitized.hpp"
#include "tests/figure_text.hpp"
#include "tests/temp_dir.hpp"

using namespace cdpr;
using Catch::Matchers::Contains;

namespace {

const std::string kPlans = std::string(CDPR_SOURCE_DIR) + "/plans/";

studies::StudyContext context(const std::string& out) {
  studies::StudyContext ctx;
  ctx.robot = core::preset_robot("cdpr4");
  ctx.out_dir = out;
  return ctx;
}

std::string plan_error(const std::string& text) {
  try {
    const studies::Plan plan = studies::parse_plan(text, "bad.toml");
    studies::validate_plan(context("/nonexistent"), plan);
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "no error";
}

const char* kSmallPlan = R"(name = "small"
robot = "cdpr4"
[rw_max]
spacing = 0.25
[design]
type = "full"
[[factor]]
name = "h"
parameter = "pulley.lever_arm"
levels = [0.100, 0.150]
[[factor]]
name = "r_p"
parameter = "pulley.radius"
levels = [0.035, 0.098]
[[response]]
name = "index"
kind = "global_index"
region = "rw_c"
points = 1000
)";

// kSmallPlan, on a coarser grid with fewer index points in a sanitized build (tests/sanitized.hpp).
std::string sized_small_plan() {
  std::string text = kSmallPlan;
  if (test::kSanitized) {
    text.replace(text.find("spacing = 0.25"), 14, "spacing = 0.5");
    text.replace(text.find("points = 1000"), 13, "points = 125");
  }
  return text;
}

// The error of kSmallPlan with its response's kind and keys replaced by `kind_and_keys`.
std::string response_error(const std::string& kind_and_keys) {
  std::string text = kSmallPlan;
  const std::size_t kind = text.find("kind = \"global_index\"");
  return plan_error(text.replace(kind, text.size() - kind, kind_and_keys));
}

}  // namespace

TEST_CASE("Plan files: the paper's plan gives study doe's RW_C, indices and effects bit for bit", "[studies][plan]") {
  const test::TempDir dir;
  studies::Plan plan = studies::load_plan_file(kPlans + "paper_table2.toml");
  const double spacing = test::sized(0.25, 0.5);
  const std::size_t points = test::sized<std::size_t>(1000, 125);
  plan.rw_spacing = spacing;
  std::get<studies::GlobalIndexResponse>(plan.responses.front().settings).index.points = points;
  const studies::PlanResult result = studies::run_plan(context(dir.file("plan")), plan);
  const paper::DoeResult doe = paper::run_paper_doe(context(dir.file("doe")), {{studies::IndexRule::kGrid, points}, {spacing}});
  REQUIRE(result.rw_c);
  CHECK(result.rw_c->min == doe.runs.rw_c.min);
  CHECK(result.rw_c->max == doe.runs.rw_c.max);
  REQUIRE(result.runs.size() == doe.runs.runs.size());
  for (std::size_t i = 0; i < result.runs.size(); ++i) CHECK(result.runs[i].values[0] == doe.runs.runs[i].index.index);
  const auto& effects = result.analyses.front().effects->effects;
  REQUIRE(effects.size() == doe.runs.effects.effects.size());
  for (std::size_t e = 0; e < effects.size(); ++e) {
    CHECK(effects[e].label == doe.runs.effects.effects[e].label);
    CHECK(effects[e].value == doe.runs.effects.effects[e].value);
  }
}

TEST_CASE("Plan files: the mass fraction, the per-cable E and the compensation plans run from the command line",
          "[studies][plan]") {
  const test::TempDir dir;
  for (const char* name : {"mass_fraction", "cable_e_factorial", "compensation_e_band"}) {
    INFO(name);
    const std::string out = dir.file(name);
    std::ostringstream log, err;
    const int code = app::run_cli({"run", kPlans + name + ".toml", "--out", out, "--quiet", "--points", "27",
                                   "--rw-spacing", "0.5"}, log, err);
    INFO(err.str());
    REQUIRE(code == 0);
    const auto summary = nlohmann::json::parse(std::ifstream(out + "/summary.json"));
    CHECK(summary["runs"].size() == (std::string(name) == "cable_e_factorial" ? 16u : 8u));
    for (const auto& [response, effects] : summary["effects"].items()) {
      for (const auto& [label, value] : effects.items()) CHECK(std::isfinite(value.get<double>()));
    }
    CHECK(std::filesystem::exists(out + "/runs.csv"));
    CHECK(std::filesystem::exists(out + "/report.md"));
    CHECK(std::filesystem::exists(out + "/report.html"));
    CHECK(test::clipped_figure_texts(out).empty());
    CHECK_FALSE(std::filesystem::exists(out + "/.checkpoint"));
  }
  const auto mass = nlohmann::json::parse(std::ifstream(dir.file("mass_fraction") + "/summary.json"));
  CHECK(mass["design"]["resolution"] == "IV");
  CHECK(mass["design"]["aliases"].size() == 7);
  CHECK(mass["lenth"]["index"].contains("pse"));
}

TEST_CASE("Plan files: the sensitivity plans run from the command line at a few samples", "[studies][plan][sobol]") {
  const test::TempDir dir;
  for (const char* name : {"e_per_cable_sr", "e_per_cable_dr", "tolerances_morris", "e_equal_sr"}) {
    INFO(name);
    const std::string out = dir.file(name);
    std::vector<std::string> args = {"run", kPlans + name + ".toml", "--out", out, "--quiet"};
    if (std::string(name) != "e_equal_sr") args.insert(args.end(), {"--samples", "2"});
    std::ostringstream log, err;
    const int code = app::run_cli(args, log, err);
    INFO(err.str());
    REQUIRE(code == 0);
    const auto summary = nlohmann::json::parse(std::ifstream(out + "/summary.json"));
    if (std::string(name) == "tolerances_morris") {
      CHECK(summary["runs"].size() == 2u * 12u);
      CHECK(summary["morris"]["index"].contains("r_p"));
    } else if (std::string(name) != "e_equal_sr") {
      CHECK(summary["runs"].size() == 2u * 6u);
      CHECK(summary["sobol"]["index"]["E3"].contains("ST_high"));
    }
    CHECK(std::filesystem::exists(out + "/report.md"));
    CHECK(test::clipped_figure_texts(out).empty());
  }
  std::ostringstream log, err;
  CHECK(app::run_cli({"run", kPlans + "mass_fraction.toml", "--samples", "4"}, log, err) != 0);
  CHECK_THAT(err.str(), Contains("--samples applies to sobol, morris and lhs designs"));
}

TEST_CASE("Plan files: a new factor, a new response, a fractional design by resolution, a mixed-level ANOVA", "[studies][plan]") {
  const test::TempDir dir;
  const std::string text = R"(name = "new"
robot = "cdpr4"
[design]
type = "fractional"
resolution = 3
[[factor]]
name = "A"
parameter = "pulleys[1].z"
levels = [4.8, 5.0]
[[factor]]
name = "B"
parameter = "gravity"
levels = [9.0, 9.81]
[[factor]]
name = "C"
parameter = "cable.diameter"
levels = [0.004, 0.005]
[[response]]
name = "mean_error"
kind = "mean_error_at"
points = [[0.0, 0.0, 1.0], [0.5, 0.5, 2.0]]
[[response]]
name = "worst"
kind = "max_error"
region = { min = [-1.0, -1.0, 0.5], max = [1.0, 1.0, 3.0] }
points = 27
)";
  const studies::PlanResult fraction = studies::run_plan(context(dir.file("a")), studies::parse_plan(text, "new.toml"));
  CHECK(fraction.runs.size() == 4);  // 2^(3-1), resolution III
  CHECK(fraction.design->two_level->resolution_label() == "III");
  CHECK(fraction.value_names == std::vector<std::string>{"mean_error", "worst"});
  CHECK(fraction.analyses[0].effects->effects.size() == 3);

  std::string mixed = kSmallPlan;
  mixed.replace(mixed.find("levels = [0.100, 0.150]"), 23, "levels = [0.100, 0.125, 0.150]");
  const studies::PlanResult multi = studies::run_plan(context(dir.file("b")), studies::parse_plan(mixed, "mixed.toml"));
  CHECK(multi.runs.size() == 6);
  REQUIRE(multi.analyses[0].anova);
  CHECK(multi.analyses[0].anova->terms.size() == 3);  // h, r_p, h:r_p
  CHECK_FALSE(multi.analyses[0].effects);
}

TEST_CASE("Plan files: a broken plan gets a located message and no run", "[studies][plan]") {
  std::string bad = kSmallPlan;
  CHECK_THAT(plan_error("name = \"x\"\nrobot = \"cdpr4\"\n[design\n"), Contains("bad.toml:3:") && Contains("malformed TOML"));
  bad = kSmallPlan;
  bad.replace(bad.find("pulley.radius"), 13, "pulley.radios");
  CHECK_THAT(plan_error(bad), Contains("unknown parameter \"pulley.radios\" (did you mean \"pulley.radius\"?)"));
  bad = kSmallPlan;
  bad.replace(bad.find("points = 1000"), 13, "pionts = 1000");
  CHECK_THAT(plan_error(bad), Contains("bad.toml:19:1: response[1].pionts: unknown key (did you mean \"points\"?)"));
  bad = kSmallPlan;
  bad.replace(bad.find("[0.035, 0.098]"), 14, "[0.035, 0.120]");
  CHECK_THAT(plan_error(bad), Contains("factor \"r_p\" (pulley.radius) at level 0.12") &&
                                  Contains("lever arm h = 0.1 m must be at least the radius r_p = 0.12 m"));
  bad = kSmallPlan;
  bad.replace(bad.find("type = \"full\""), 13, "type = \"fractionl\"");
  CHECK_THAT(plan_error(bad), Contains("design.type") && Contains("(did you mean \"fractional\"?)"));
  bad = kSmallPlan;
  bad.replace(bad.find("region = \"rw_c\""), 15, "region = { min = [-3, 0, 0], max = [0, 1, 1] }");
  CHECK_THAT(plan_error(bad), Contains("response \"index\": its box is not inside the frame"));
  bad = kSmallPlan;
  bad.replace(bad.find("parameter = \"pulley.lever_arm\""), 30, "parameter = \"winches[5].z\"");
  CHECK_THAT(plan_error(bad), Contains("index 5 must be between 1 and 4"));
  // An index beyond an int is out of range too, not an uncaught exception (found by fuzzing).
  bad = kSmallPlan;
  bad.replace(bad.find("parameter = \"pulley.lever_arm\""), 30, "parameter = \"winches[99999999999].z\"");
  CHECK_THAT(plan_error(bad), Contains("index 99999999999 must be between 1 and 4"));
}

TEST_CASE("Plan files: a broken response gets its kind's keys, or every kind with the nearest", "[studies][plan]") {
  CHECK_THAT(response_error("kind = \"global_idx\"\n"),
             Contains("bad.toml:17:8: response[1].kind: \"global_idx\" is not a response kind (did you mean "
                      "\"global_index\"?) (allowed: global_index, rw_max_volume, max_error, r_v, errors_at, "
                      "mean_error_at, path_reach, expression, compensated_global_index, compensated_error_at, measured)"));
  CHECK_THAT(response_error("kind = \"max_error\"\nregion = \"rw_c\"\n"),
             Contains("bad.toml:18:10: response[1].region: max_error needs a box"));
  CHECK_THAT(response_error("kind = \"r_v\"\nlimit = 0.01\npoints = 8\n"),
             Contains("bad.toml:19:1: response[1].points: unknown key (allowed: name, kind, limit, cell, of, rule)"));
  CHECK_THAT(response_error("kind = \"r_v\"\nlimit = -0.01\n"), Contains("bad.toml:18:9: response[1].limit: must be >= 0"));
  CHECK_THAT(response_error("kind = \"r_v\"\nlimit = 0.01\nrule = \"counting\"\n"),
             Contains("response[1].rule") && Contains("counting") && Contains("adaptive"));
  CHECK_THAT(response_error("kind = \"errors_at\"\npoints = [[0, 0, 1], [0, 0, 99]]\n"),
             Contains("response \"index\": ") && Contains("99"));
  CHECK_THAT(response_error("kind = \"path_reach\"\nfrom = [0, 0, 1]\nto = [0, 0, 1]\n"),
             Contains("response \"index\": path --from and --to are the same point"));
  CHECK_THAT(response_error("kind = \"expression\"\nexpression = \"2 * index\"\n"),
             Contains("bad.toml: response \"index\": ") && Contains("index") &&
                 Contains("(it may use the numeric factors and the responses listed before it)"));
}

TEST_CASE("Plan files: the all-cable model from [model]", "[studies][plan][all_cables]") {
  std::string text = sized_small_plan();
  text.replace(text.find("[rw_max]"), 8, "[model]\ncables = \"all\"\n[rw_max]");
  const studies::Plan plan = studies::parse_plan(text, "all.toml");
  CHECK(plan.options.model.cables == core::CableModel::kAll);
  const test::TempDir dir;
  const studies::PlanResult all = studies::run_plan(context(dir.file("all")), plan);
  const studies::PlanResult best3 = studies::run_plan(context(dir.file("best3")), studies::parse_plan(sized_small_plan(), "b.toml"));
  REQUIRE(all.runs.size() == best3.runs.size());
  for (std::size_t i = 0; i < all.runs.size(); ++i) {
    CHECK(std::isfinite(all.runs[i].values[0]));
    CHECK(all.runs[i].values[0] != best3.runs[i].values[0]);
  }
  std::string bad = kSmallPlan;
  bad.replace(bad.find("[rw_max]"), 8, "[model]\ncables = \"three\"\n[rw_max]");
  CHECK_THAT(plan_error(bad), Contains("model.cables") && Contains("is not one of best3, all"));
}

TEST_CASE("Plan files: a plan changed since the checkpoint is refused, not mixed", "[studies][plan]") {
  const test::TempDir dir;
  const std::string plan = dir.file("plan.toml"), out = dir.file("out");
  std::ofstream(plan) << kSmallPlan;
  std::filesystem::create_directories(out + "/.checkpoint");
  std::ofstream(out + "/.checkpoint/plan.hash") << "0123456789abcdef\n";  // a checkpoint of another plan
  std::ostringstream log, err;
  CHECK(app::run_cli({"run", plan, "--out", out, "--quiet", "--resume"}, log, err) != 0);
  CHECK_THAT(err.str(), Contains("the plan file changed since the checkpoint"));
  CHECK(app::run_cli({"run", plan, "--out", out, "--quiet"}, log, err) == 0);  // without --resume: a new run
}

TEST_CASE("Plan files: the index rule key, its errors, and runs.csv with one line a run", "[studies][plan][index]") {
  std::string fast = kSmallPlan;
  fast.replace(fast.find("points = 1000"), 13, "rule = \"fast\"\ncells = 2\nsamples = 64");
  const studies::Plan plan = studies::parse_plan(fast, "fast.toml");
  const studies::IndexSettings& index = std::get<studies::GlobalIndexResponse>(plan.responses.front().settings).index;
  CHECK(index.rule == studies::IndexRule::kSurrogate);
  CHECK(index.cells == 2);
  CHECK(index.samples == 64);
  std::string bad = kSmallPlan;
  bad.replace(bad.find("points = 1000"), 13, "rule = \"gauss\"");
  CHECK_THAT(plan_error(bad), Contains("bad.toml:19:") && Contains("\"gauss\" is not one of grid, surrogate, fast"));
  bad.replace(bad.find("rule = \"gauss\""), 14, "rule = \"surrogate\"\ncells = 5");
  CHECK_THAT(plan_error(bad), Contains("--index-cells = 5 must be even"));

  const test::TempDir dir;
  const std::string path = dir.file("fast.toml");
  std::ofstream(path) << fast;
  std::ostringstream log, err;
  const std::string out = dir.file("out");
  REQUIRE(app::run_cli({"run", path, "--out", out, "--quiet", "--rw-spacing", "0.5"}, log, err) == 0);
  const auto summary = nlohmann::json::parse(std::ifstream(out + "/summary.json"));
  REQUIRE(summary["runs"].size() == 4);
  for (const auto& run : summary["runs"]) {
    CHECK(run["index_solves"].get<std::size_t>() <= 125);  // (2K + 1)^3 nodes
    CHECK(run["index_solves"].get<std::size_t>() > 0);
    CHECK(run["index_error"]["index"].get<double>() >= 0.0);
  }
  std::ifstream csv(out + "/runs.csv");
  std::vector<std::string> lines;
  for (std::string line; std::getline(csv, line);) lines.push_back(line);
  REQUIRE(lines.size() == 5);  // the header and four runs
  CHECK_THAT(lines[0], Contains("index_error"));

  // --index-rule overrides the plan's; a bad one is refused before any run.
  const std::string grid_out = dir.file("grid");
  REQUIRE(app::run_cli({"run", path, "--out", grid_out, "--quiet", "--rw-spacing", "0.5", "--index-rule", "grid",
                        "--points", "27"}, log, err) == 0);
  const auto grid = nlohmann::json::parse(std::ifstream(grid_out + "/summary.json"));
  CHECK(grid["runs"][0]["index_solves"].get<std::size_t>() == 27);
  std::ostringstream bad_err;
  CHECK(app::run_cli({"run", path, "--out", dir.file("bad"), "--index-rule", "gaus"}, log, bad_err) != 0);
  CHECK_THAT(bad_err.str(), Contains("\"gaus\" is not one of grid, surrogate, fast"));
  CHECK_FALSE(std::filesystem::exists(dir.file("bad") + "/summary.json"));
}

TEST_CASE("Plan files: the controller is a factor, on a robot imported from CASPR", "[studies][plan][controller]") {
  const test::TempDir dir;
  const std::string out = dir.file("ipanema2");
  std::ostringstream log, err;
  const int code = app::run_cli({"run", kPlans + "ipanema2_controller.toml", "--out", out, "--quiet"}, log, err);
  INFO(err.str());
  REQUIRE(code == 0);  // its expectations hold
  const auto summary = nlohmann::json::parse(std::ifstream(out + "/summary.json"));
  REQUIRE(summary["runs"].size() == 4u);
  for (const auto& run : summary["runs"]) {
    const double index = run["responses"]["index"].get<double>();
    if (run["factors"]["C"] == "pretensioned") CHECK(index < 1e-9);
    else CHECK(index > 1e-4);  // the standard controller: the platform sinks on its stretched cables
  }
}
