// Plans that check themselves ([[expect]]): on an analytic response whose effects are known
// by hand, each kind of expectation holds or fails as it should, with its value; malformed or
// uncheckable expectations are refused before any run with file, line and column; `cdpr run`
// exits 3 and writes a JUnit file when one fails.
#include <catch2/catch.hpp>

#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "app/run_cli.hpp"
#include "studies/plan/plan_file.hpp"
#include "studies/plan/plan_run.hpp"
#include "tests/studies/plan_refusal.hpp"
#include "tests/temp_dir.hpp"

using namespace cdpr;
using Catch::Matchers::Contains;

namespace {

// y = M - 1e-9 E + 1e-12 M E at M in {100, 300} kg, E in {1e11, 2e11} Pa: the runs are
// 10, 230, -80 and 160, so the effects are M = 230, E = -80, M:E = 10 and the mean 80.
const char* kAnalyticPlan = R"(name = "analytic"
robot = "cdpr4"
[design]
type = "full"
[[factor]]
name = "M"
parameter = "platform_mass"
levels = [100, 300]
[[factor]]
name = "E"
parameter = "cable.young_modulus"
levels = [1e11, 2e11]
[[response]]
name = "y"
kind = "expression"
expression = "M - 1e-9 * E + 1e-12 * M * E"
)";

// The outcome of one expectation (an [[expect]] table's body) on the analytic plan.
studies::ExpectationOutcome check(const std::string& body) {
  const studies::Plan plan = studies::parse_plan(std::string(kAnalyticPlan) + "[[expect]]\n" + body, "analytic.toml");
  const studies::PlanResult result = studies::run_plan(test::plan_context(), plan);
  REQUIRE(result.expectations.size() == 1);
  return result.expectations.front();
}

}  // namespace

TEST_CASE("Plan expectations: effects of an analytic response against their hand values", "[studies][plan][expect]") {
  const studies::ExpectationOutcome largest = check("largest = \"M\"\ntolerance = 0\n");
  CHECK(largest.holds);
  CHECK(largest.value == Approx(230.0));
  CHECK_FALSE(check("largest = \"E\"\ntolerance = 0\n").holds);

  CHECK(check("effect = \"M\"\nsign = \"+\"\ntolerance = 0\n").holds);
  const studies::ExpectationOutcome e_negative = check("effect = \"E\"\nsign = \"-\"\ntolerance = 0\n");
  CHECK(e_negative.holds);
  CHECK(e_negative.value == Approx(-80.0));
  CHECK_THAT(e_negative.detail, Contains("E = -80") && Contains("must be < -0"));
  CHECK_FALSE(check("effect = \"E\"\nsign = \"+\"\ntolerance = 0\n").holds);
  CHECK_FALSE(check("effect = \"E\"\nsign = \"-\"\ntolerance = 100\n").holds);  // -80 is not beyond -100

  CHECK(check("order = [\"M\", \"E\", \"M:E\"]\ntolerance = 60\n").holds);  // gaps 150 and 70
  CHECK_FALSE(check("order = [\"M\", \"E\", \"M:E\"]\ntolerance = 80\n").holds);
  CHECK_FALSE(check("order = [\"E\", \"M\"]\ntolerance = 0\n").holds);

  const studies::ExpectationOutcome interaction = check("effect = \"E:M\"\nmin = 9.99\nmax = 10.01\ntolerance = 0\n");
  CHECK(interaction.holds);  // written in either order
  CHECK(interaction.value == Approx(10.0));
  const studies::ExpectationOutcome ratio = check("effect = \"M:E\"\nratio_to = \"M\"\nmax = 0.05\ntolerance = 0\n");
  CHECK(ratio.holds);
  CHECK(ratio.value == Approx(10.0 / 230.0));
  CHECK_FALSE(check("effect = \"M:E\"\nratio_to = \"M\"\nmax = 0.04\ntolerance = 0\n").holds);
  CHECK(check("effect = \"M:E\"\nratio_to = \"M\"\nmax = 0.04\ntolerance = 0.01\n").holds);  // widened by it
}

TEST_CASE("Plan expectations: responses and best runs of the analytic plan", "[studies][plan][expect]") {
  const studies::ExpectationOutcome mean = check("statistic = \"mean\"\nmin = 79.99\nmax = 80.01\ntolerance = 0\n");
  CHECK(mean.holds);
  CHECK(mean.value == Approx(80.0));
  CHECK(check("statistic = \"each\"\nmin = -80.01\nmax = 230.01\ntolerance = 0\n").holds);
  CHECK_FALSE(check("statistic = \"each\"\nmin = -79\ntolerance = 0\n").holds);
  const studies::ExpectationOutcome highest = check("statistic = \"max\"\nmax = 200\ntolerance = 0\n");
  CHECK_FALSE(highest.holds);
  CHECK(highest.value == Approx(230.0));

  CHECK(check("best_runs = \"lowest\"\nat = { M = 100, E = 2e11 }\ntolerance = 0\n").holds);
  CHECK(check("best_runs = \"highest\"\nat = { M = 300, E = 1e11 }\ntolerance = 69.9\n").holds);  // 230 against 160
  CHECK_FALSE(check("best_runs = \"highest\"\nat = { M = 300, E = 1e11 }\ntolerance = 70.1\n").holds);
  CHECK(check("best_runs = \"highest\"\namong = { E = 2e11 }\nat = { M = 300 }\ntolerance = 0\n").holds);
  CHECK(check("best_runs = \"lowest\"\nat = [{ M = 100, E = 2e11 }, { M = 100, E = 1e11 }]\ntolerance = 0\n").holds);
  CHECK_FALSE(check("best_runs = \"lowest\"\nat = [{ M = 100, E = 2e11 }, { M = 300, E = 2e11 }]\ntolerance = 0\n").holds);
  // Each expected run stands for one of the best: both lowest runs are at M = 100, neither at (300, 1e11).
  CHECK_FALSE(check("best_runs = \"lowest\"\nat = [{ M = 100 }, { M = 300, E = 1e11 }]\ntolerance = 0\n").holds);

  // Lenth's margins of three effects: the check reports |M| against the ME it computed.
  const studies::ExpectationOutcome lenth = check("effect = \"M\"\nsignificant = \"lenth_me\"\ntolerance = 0\n");
  CHECK(lenth.value == Approx(230.0));
  CHECK_THAT(lenth.detail, Contains("must exceed ME = "));
}

TEST_CASE("Plan expectations: malformed or uncheckable ones are refused before any run", "[studies][plan][expect]") {
  const std::string plan(kAnalyticPlan);
  CHECK_THAT(test::plan_refusal(plan + "[[expect]]\nlargest = \"M\"\n"),
             Contains("bad.toml:17:1: expect[1].tolerance: missing: every expectation states its tolerance"));
  CHECK_THAT(test::plan_refusal(plan + "[[expect]]\nlargest = \"M\"\nsign = \"-\"\ntolerance = 0\n"),
             Contains("one check per [[expect]]: sign, largest given together"));
  CHECK_THAT(test::plan_refusal(plan + "[[expect]]\nlargest = \"M\"\nmin = 3\ntolerance = 0\n"),
             Contains("expect[1].min: unknown key"));
  CHECK_THAT(test::plan_refusal(plan + "[[expect]]\neffect = \"M\"\nsign = \"down\"\ntolerance = 0\n"),
             Contains("expect[1].sign: must be \"-\" or \"+\""));
  CHECK_THAT(test::plan_refusal(plan + "[[expect]]\nlargest = \"X\"\ntolerance = 0\n"),
             Contains("bad.toml:17:1: expect: \"X\" is not a factor of the plan (M, E)"));
  CHECK_THAT(test::plan_refusal(plan + "[[expect]]\nresponse = \"z\"\nlargest = \"M\"\ntolerance = 0\n"),
             Contains("response \"z\" is not one of y"));
  CHECK_THAT(test::plan_refusal(plan + "[[expect]]\neffect = \"M\"\nsignificant = \"anova\"\ntolerance = 0\n"),
             Contains("only a complete factorial that is mixed-level or replicated has an ANOVA"));
  CHECK_THAT(test::plan_refusal(plan + "[[expect]]\nsobol = \"M\"\nmin = 0.1\ntolerance = 0\n"),
             Contains("Sobol' indices need design.type = \"sobol\""));
  CHECK_THAT(test::plan_refusal(plan + "[[expect]]\nbest_runs = \"lowest\"\nat = { Q = 1 }\ntolerance = 0\n"),
             Contains("\"Q\" is not a factor of the plan"));
  CHECK_THAT(test::plan_refusal(plan + "[[expect]]\nbest_runs = \"lowest\"\nat = { M = 150 }\ntolerance = 0\n"),
             Contains("at: no run of the design is at {M = 150}"));
  CHECK_THAT(test::plan_refusal(plan + "[[expect]]\neffect = \"M:M\"\nsign = \"-\"\ntolerance = 0\n"),
             Contains("\"M:M\" names factor M twice"));
  CHECK_THAT(test::plan_refusal(plan + "[[expect]]\nstatistic = \"mean\"\nmin = 3\nmax = 1\ntolerance = 0\n"),
             Contains("expect[1].max: max = 1 is below min = 3"));

  // A half fraction T = M:E estimates M:E only together with T: the chain's leader is T.
  std::string fraction = plan;
  fraction.replace(fraction.find("type = \"full\""), 13, "type = \"fractional\"\ngenerators = [\"T=M:E\"]");
  fraction.replace(fraction.find("[[response]]"), 12,
                   "[[factor]]\nname = \"T\"\nparameter = \"cable.max_tension\"\nlevels = [5000, 6000]\n[[response]]");
  CHECK(test::plan_refusal(fraction) == "no error");
  CHECK_THAT(test::plan_refusal(fraction + "[[expect]]\neffect = \"E:M\"\nsign = \"-\"\ntolerance = 0\n"),
             Contains("expect: M:E is aliased in this design (T = M:E): expect its chain's leader, T"));
}

TEST_CASE("cdpr run: a failing expectation exits 3, and --junit writes every one as a test case", "[studies][plan][expect][cli]") {
  const test::TempDir dir;
  const std::string plan = dir.file("analytic.toml");
  std::ofstream(plan) << kAnalyticPlan << "[[expect]]\nlargest = \"M\"\ntolerance = 0\n"
                      << "[[expect]]\neffect = \"E\"\nsign = \"+\"\ntolerance = 0\n";
  std::ostringstream out, err;
  const int code = app::run_cli({"run", plan, "--out", dir.file("out"), "--junit", dir.file("junit.xml"), "--quiet"}, out, err);
  CHECK(code == 3);
  CHECK_THAT(out.str(), Contains("✔ |M| is the largest effect of y") && Contains("✘ effect E of y is positive: E = -80") &&
                            Contains("1 of 2 expectations hold"));
  std::ifstream junit(dir.file("junit.xml"));
  std::stringstream xml;
  xml << junit.rdbuf();
  CHECK_THAT(xml.str(), Contains("<testsuite name=\"analytic\" tests=\"2\" failures=\"1\"") &&
                            Contains("name=\"expect[2]: effect E of y is positive\"") && Contains("<failure message=\"E = -80"));
  std::ifstream summary(dir.file("out") + "/summary.json");
  const nlohmann::json doc = nlohmann::json::parse(summary);
  CHECK(doc["expectations_hold"] == false);
  REQUIRE(doc["expectations"].size() == 2);
  CHECK(doc["expectations"][1]["holds"] == false);
  CHECK(doc["expectations"][1]["value"].get<double>() == Approx(-80.0));
  CHECK(doc["expectations"][1]["where"] == plan + ":20:1");
}
