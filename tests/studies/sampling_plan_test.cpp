// Plans with sampling designs: the estimators checked through the whole plan path on
// analytic functions (expressions, no robot), a small robot plan, and bad plans refused.
#include <catch2/catch.hpp>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include "engine/stage_cache.hpp"
#include "studies/plan/plan_file.hpp"
#include "studies/plan/plan_output.hpp"
#include "studies/plan/plan_run.hpp"
#include "tests/temp_dir.hpp"

using namespace cdpr;
using Catch::Matchers::Contains;

namespace {

studies::StudyContext sampling_context(const std::string& out) {
  studies::StudyContext ctx;
  ctx.robot = core::preset_robot("cdpr4");
  ctx.out_dir = out;
  return ctx;
}

std::string factor(const std::string& name, double low, double high) {
  return "[[factor]]\nname = \"" + name + "\"\ndistribution = { type = \"uniform\", low = " + std::to_string(low) +
         ", high = " + std::to_string(high) + " }\n";
}

std::string sampling_plan_error(const std::string& text) {
  try {
    studies::validate_plan(sampling_context("/nonexistent"), studies::parse_plan(text, "bad.toml"));
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "no error";
}

const std::string kPi = "3.141592653589793";

}  // namespace

TEST_CASE("Sampling plans: Ishigami's indices through a plan of expressions", "[studies][plan][sobol]") {
  std::string text = "name = \"ishigami\"\n[design]\ntype = \"sobol\"\nsamples = 2048\nseed = 3\n";
  for (const char* x : {"x1", "x2", "x3"}) {
    text += std::string("[[factor]]\nname = \"") + x + "\"\ndistribution = { type = \"uniform\", low = -" + kPi +
            ", high = " + kPi + " }\n";
  }
  text += "[[response]]\nname = \"y\"\nkind = \"expression\"\nexpression = \"sin(x1) + 7*sin(x2)^2 + 0.1*x3^4*sin(x1)\"\n";
  text += "[[response]]\nname = \"twice\"\nkind = \"expression\"\nexpression = \"2 * y\"\n";
  // Sobol' expectations: S(x2) = 0.4424, the interval of ST(x3) = 0.2437 above 0.15, S(x1) not above 0.5.
  text += "[[expect]]\nresponse = \"y\"\nsobol = \"x2\"\nmin = 0.40\nmax = 0.48\ntolerance = 0\n";
  text += "[[expect]]\nresponse = \"y\"\nsobol = \"x3\"\nindex = \"ST\"\ninterval = true\nmin = 0.15\ntolerance = 0\n";
  text += "[[expect]]\nresponse = \"y\"\nsobol = \"x1\"\nmin = 0.5\ntolerance = 0\n";
  const test::TempDir dir;
  const studies::PlanResult r = studies::run_plan(sampling_context(dir.path().string()), studies::parse_plan(text, "ishigami.toml"));
  REQUIRE(r.runs.size() == 2048 * 5);
  REQUIRE(r.analyses.size() == 2);
  const double S[3] = {0.3139, 0.4424, 0.0}, ST[3] = {0.5576, 0.4424, 0.2437};
  for (int i = 0; i < 3; ++i) {
    const sensitivity::SobolIndex& s = r.analyses[0].sobol->indices[static_cast<std::size_t>(i)];
    const double ws = 0.5 * (s.S_high - s.S_low), wt = 0.5 * (s.ST_high - s.ST_low);
    INFO("x" << i + 1 << ": S " << s.S << " [" << s.S_low << ", " << s.S_high << "], ST " << s.ST);
    CHECK(S[i] >= s.S_low - ws);
    CHECK(S[i] <= s.S_high + ws);
    CHECK(ST[i] >= s.ST_low - wt);
    CHECK(ST[i] <= s.ST_high + wt);
    // A response scaled by 2 has the same indices.
    CHECK(r.analyses[1].sobol->indices[static_cast<std::size_t>(i)].S == Approx(s.S).margin(1e-12));
  }
  CHECK(r.analyses[0].statistics->mean == Approx(3.5).margin(0.1));  // E[y] = a / 2
  REQUIRE(r.expectations.size() == 3);
  CHECK(r.expectations[0].holds);
  CHECK(r.expectations[0].value == Approx(r.analyses[0].sobol->indices[1].S));
  CHECK(r.expectations[1].holds);
  CHECK_FALSE(r.expectations[2].holds);
  studies::StudyContext ctx = sampling_context(dir.file("out"));
  studies::write_plan(ctx, r);
  const auto summary = nlohmann::json::parse(std::ifstream(dir.file("out") + "/summary.json"));
  for (const char* key : {"S", "S_low", "S_high", "ST", "ST_low", "ST_high"}) CHECK(summary["sobol"]["y"]["x1"].contains(key));
  CHECK(summary["design"]["runs"] == 10240);
  CHECK(std::filesystem::exists(dir.file("out") + "/report.md"));
  CHECK(std::filesystem::exists(dir.file("out") + "/sobol_y.gp"));
}

TEST_CASE("Sampling plans: Morris ranks an expression's inputs, a Latin hypercube samples a normal", "[studies][plan][morris]") {
  std::string text = "name = \"morris\"\n[design]\ntype = \"morris\"\nsamples = 40\nseed = 5\n";
  for (const char* x : {"x1", "x2", "x3", "x4", "x5"}) text += factor(x, 0.0, 1.0);
  text += "[[response]]\nname = \"y\"\nkind = \"expression\"\nexpression = \"8*x1^2 + 4*x2 + 2*x3*x4 + 0.1*x5\"\n";
  const test::TempDir dir;
  const studies::PlanResult m = studies::run_plan(sampling_context(dir.path().string()), studies::parse_plan(text, "m.toml"));
  REQUIRE(m.runs.size() == 40 * 6);
  const auto& mu = *m.analyses[0].morris;
  CHECK(mu[0].mu_star > mu[1].mu_star);
  CHECK(mu[1].mu_star > mu[2].mu_star);
  CHECK(mu[2].mu_star > mu[4].mu_star);
  CHECK(mu[1].mu_star == Approx(4.0).margin(1e-9));  // linear: its coefficient, sigma 0
  CHECK(mu[1].sigma == Approx(0.0).margin(1e-9));

  const std::string lhs = "name = \"lhs\"\n[design]\ntype = \"lhs\"\nsamples = 2000\nseed = 2\n[[factor]]\nname = \"x\"\n"
                          "distribution = { type = \"normal\", mean = 2.0, sd = 0.5 }\n[[response]]\nname = \"y\"\n"
                          "kind = \"expression\"\nexpression = \"x\"\n";
  const studies::PlanResult l = studies::run_plan(sampling_context(dir.file("lhs")), studies::parse_plan(lhs, "l.toml"));
  CHECK(l.analyses[0].statistics->mean == Approx(2.0).margin(0.005));
  CHECK(l.analyses[0].statistics->sd == Approx(0.5).margin(0.01));
  CHECK(l.analyses[0].statistics->median == Approx(2.0).margin(0.01));
}

TEST_CASE("Sampling plans: each cable's E on a robot, resumed from its batches", "[studies][plan][sobol]") {
  const std::string text = R"(name = "e"
robot = "cdpr4"
[fixed]
"pulley.joint" = "sr"
[design]
type = "sobol"
samples = 8
[[factor]]
name = "E1"
parameter = "cable.young_modulus[1]"
distribution = { type = "uniform", low = 67.2e9, high = 137.2e9 }
[[factor]]
name = "E2"
parameter = "cable.young_modulus[2]"
distribution = { type = "uniform", low = 67.2e9, high = 137.2e9 }
[[response]]
name = "index"
kind = "global_index"
region = { min = [-1.5, -1.5, 0.5], max = [1.5, 1.5, 3.0] }
rule = "fast"
cells = 2
samples = 64
[[response]]
name = "error"
kind = "errors_at"
points = [[1.0, 0.0, 1.0]]
[[response]]
name = "index_mm"
kind = "expression"
expression = "1000 * index + 0 * error_1"
)";
  const test::TempDir dir;
  studies::StudyContext ctx = sampling_context(dir.path().string());
  ctx.stages = std::make_shared<engine::StageCache>(dir.file("stages.json"), false);
  const studies::Plan plan = studies::parse_plan(text, "e.toml");
  const studies::PlanResult first = studies::run_plan(ctx, plan);
  REQUIRE(first.runs.size() == 32);
  REQUIRE(first.analyses.size() == 3);
  REQUIRE(first.analyses[0].sobol);
  for (const auto& s : first.analyses[0].sobol->indices) CHECK(std::isfinite(s.ST));
  for (const studies::PlanRun& run : first.runs) CHECK(run.values[2] == Approx(1000 * run.values[0]));
  // E1 and E2 of run 1 reach the robot.
  CHECK(first.runs[0].robot.young_modulus(0) == std::stod(first.runs[0].levels[0]));
  ctx.stages = std::make_shared<engine::StageCache>(dir.file("stages.json"), true);
  engine::EngineReport report;
  ctx.engine.report = &report;
  const studies::PlanResult again = studies::run_plan(ctx, plan);
  CHECK(report.evaluated == 0);  // every batch from the cache
  for (std::size_t i = 0; i < again.runs.size(); ++i) CHECK(again.runs[i].values == first.runs[i].values);
}

TEST_CASE("Sampling plans: bad plans refused before any run", "[studies][plan]") {
  const std::string head = "name = \"x\"\n[design]\ntype = \"sobol\"\nsamples = 16\n";
  const std::string y = "[[response]]\nname = \"y\"\nkind = \"expression\"\nexpression = \"x1 + 1\"\n";
  CHECK_THAT(sampling_plan_error(head + "[[factor]]\nname = \"x1\"\nlevels = [0, 1]\n" + y),
             Contains("a sobol design needs a distribution for factor \"x1\""));
  CHECK_THAT(sampling_plan_error(head + factor("x1", 0, 1) + "[[response]]\nname = \"y\"\nkind = \"expression\"\nexpression = \"x9 + 1\"\n"),
             Contains("response \"y\"") && Contains("x9"));
  CHECK_THAT(sampling_plan_error(head + factor("x1", 1, 0) + y), Contains("low = 1 must be below high = 0"));
  CHECK_THAT(sampling_plan_error("name = \"x\"\n[design]\ntype = \"sobol\"\n" + factor("x1", 0, 1) + y), Contains("design.samples"));
  CHECK_THAT(sampling_plan_error(head + "[[factor]]\nname = \"E1\"\nparameter = \"cable.young_modulus[1]\"\n"
                               "distribution = { type = \"uniform\", low = 1e9, high = 2e9 }\n" + y),
             Contains("robot: missing"));
  CHECK_THAT(sampling_plan_error("name = \"x\"\nrobot = \"cdpr4\"\n" + head.substr(11) + "[[factor]]\nname = \"E1\"\n"
                        "parameter = \"cable.young_modulus[1]\"\ndistribution = { type = \"uniform\", low = -1e9, high = 2e9 }\n" +
                        "[[response]]\nname = \"y\"\nkind = \"expression\"\nexpression = \"E1\"\n"),
             Contains("factor \"E1\"") && Contains("U[-1e+09, 2e+09]"));
  CHECK_THAT(sampling_plan_error("name = \"x\"\nrobot = \"cdpr4\"\n" + head.substr(11) + factor("x1", 0, 1) +
                        "[[response]]\nname = \"i\"\nkind = \"global_index\"\nregion = \"rw_c\"\n"),
             Contains("region = \"rw_c\" needs every run's RW_max"));
  CHECK_THAT(sampling_plan_error("name = \"x\"\nrobot = \"cdpr4\"\n[design]\ntype = \"full\"\n" + factor("x1", 0, 1) + y),
             Contains("a distribution needs type = \"sobol\""));
}
