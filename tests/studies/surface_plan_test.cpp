// Response-surface plans: a central composite design of an analytic response recovers its
// quadratic, stationary point and optimum in natural units; the optimum expectation holds and
// fails where it should; the summary carries the model; designs outside a factor's valid range
// and misplaced keys are refused before any run.
#include <catch2/catch.hpp>

#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "app/run_cli.hpp"
#include "studies/plan/measured_plan.hpp"
#include "studies/plan/plan_file.hpp"
#include "studies/plan/plan_output.hpp"
#include "studies/plan/plan_run.hpp"
#include "studies/plan/surface_output.hpp"
#include "tests/studies/plan_refusal.hpp"
#include "tests/temp_dir.hpp"

using namespace cdpr;
using Catch::Matchers::Contains;

namespace {

// y = (M - 250)^2 + 1e-18 (E - 1.2e11)^2 at M in [100, 300] kg, E in [1e11, 2e11] Pa: the
// minimum at M = 250 (coded 0.5), E = 1.2e11 (coded -0.6), inside the box.
const char* kSurfacePlan = R"(name = "bowl"
robot = "cdpr4"
[design]
type = "ccd"
alpha = "face"
center_points = 2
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
expression = "(M - 250)^2 + 1e-18 * (E - 1.2e11)^2"
)";

}  // namespace

TEST_CASE("Response-surface plans: a CCD of an analytic bowl gives its optimum in natural units", "[studies][plan][rsm]") {
  const studies::Plan plan = studies::parse_plan(std::string(kSurfacePlan) +
                                                     "[[expect]]\noptimum_at = { M = [249, 251], E = [1.19e11, 1.21e11] }\n"
                                                     "max = 1e-6\ntolerance = 0\n"
                                                     "[[expect]]\noptimum_at = { M = [100, 200] }\ntolerance = 0\n",
                                                 "bowl.toml");
  const studies::PlanResult r = studies::run_plan(test::plan_context(), plan);
  CHECK(r.runs.size() == 4 + 4 + 2);
  REQUIRE(r.analyses.front().surface);
  const studies::SurfaceAnalysis& s = *r.analyses.front().surface;
  CHECK(s.fit.residual.sum_of_squares < 1e-12 * s.fit.total.sum_of_squares);
  CHECK(s.canonical.kind == doe::StationaryKind::kMinimum);
  CHECK(s.canonical.stationary_point[0] == Approx(0.5).margin(1e-9));
  CHECK(s.canonical.stationary_point[1] == Approx(-0.6).margin(1e-9));
  CHECK(s.optimum.interior);
  const Eigen::VectorXd best = studies::natural_point(plan, s.optimum.x);
  CHECK(best[0] == Approx(250.0).epsilon(1e-9));
  CHECK(best[1] == Approx(1.2e11).epsilon(1e-9));
  REQUIRE(s.line);
  const auto [intercept, slope] = studies::natural_line(plan, *s.line);  // the best E whatever M: 1.2e11
  CHECK(slope == Approx(0.0).margin(1e-3));
  CHECK(intercept == Approx(1.2e11).epsilon(1e-9));
  REQUIRE(r.expectations.size() == 2);
  CHECK(r.expectations[0].holds);
  CHECK_FALSE(r.expectations[1].holds);
  CHECK_THAT(r.expectations[1].detail, Contains("M = 250 in [100, 200]"));

  const nlohmann::json summary = studies::plan_summary_json(r);
  const nlohmann::json& surface = summary["response_surface"]["y"];
  CHECK(surface["canonical"]["kind"] == "minimum");
  CHECK(surface["optimum"]["at"]["natural"]["M"].get<double>() == Approx(250.0));
  CHECK(surface["terms"].size() == 6);
  CHECK(summary["design"]["surface"] == "central composite (face-centred, alpha = 1)");
}

TEST_CASE("Response-surface plans: bad designs and keys are refused before any run", "[studies][plan][rsm]") {
  const std::string plan(kSurfacePlan);
  // A rotatable CCD puts its axial runs at M = 200 -+ 141 kg: 58.6 kg is valid, a mass of
  // -41 kg is not (levels [0, 400] would).
  std::string wide = plan;
  wide.replace(wide.find("levels = [100, 300]"), 19, "levels = [10, 390]");
  wide.replace(wide.find("alpha = \"face\""), 14, "alpha = \"rotatable\"");
  CHECK_THAT(test::plan_refusal(wide), Contains("factor \"M\" (platform_mass) at level -68.7") && Contains("platform_mass"));
  std::string inscribed = wide;
  inscribed.replace(inscribed.find("alpha = \"rotatable\""), 19, "alpha = \"inscribed\"");
  CHECK(test::plan_refusal(inscribed) == "no error");  // inside the levels
  CHECK_THAT(test::plan_refusal(plan + "[[expect]]\neffect = \"M\"\nsign = \"-\"\ntolerance = 0\n"),
             Contains("a ccd design fits a second-order model, not effects: expect its optimum"));
  const std::string ccd = "type = \"ccd\"\nalpha = \"face\"";
  std::string full = plan;
  full.replace(full.find(ccd), ccd.size(), "type = \"full\"\nalpha = \"face\"");
  CHECK_THAT(test::plan_refusal(full), Contains("design.alpha: applies to type = \"ccd\" only"));
  std::string goal = plan;
  goal.replace(goal.find("center_points = 2"), 17, "center_points = 2\ngoal = \"best\"");
  CHECK_THAT(test::plan_refusal(goal), Contains("design.goal: \"best\" is not min or max"));
  CHECK_THAT(test::plan_refusal(plan + "[[expect]]\noptimum_at = { Q = [1, 2] }\ntolerance = 0\n"), Contains("\"Q\" is not a factor"));
  std::string bare = plan;  // a rotatable design of two factors puts every run on one circle: centre points needed
  bare.replace(bare.find(ccd), ccd.size(), "type = \"ccd\"\nalpha = \"rotatable\"");
  bare.replace(bare.find("center_points = 2"), 17, "center_points = 0");
  CHECK_THAT(test::plan_refusal(bare), Contains("cannot estimate every term of the second-order model (rank 5 of 6)") &&
                                           Contains("needs centre points"));
  std::string bbd = plan;
  bbd.replace(bbd.find(ccd), ccd.size(), "type = \"box_behnken\"");
  CHECK_THAT(test::plan_refusal(bbd), Contains("a Box-Behnken design: 2 factors; it takes 3 to 5"));
}

namespace {

const std::string kChemical = std::string(CDPR_SOURCE_DIR) + "/plans/chemical_process.toml";
const std::string kChemicalValues = std::string(CDPR_SOURCE_DIR) + "/plans/chemical_process_responses.csv";

// The measured responses file with `line` (0-based, after the comments and header) replaced.
std::string edited_values(const test::TempDir& dir, std::size_t line, const std::string& replacement) {
  std::ifstream in(kChemicalValues);
  std::vector<std::string> lines;
  for (std::string l; std::getline(in, l);) lines.push_back(l);
  lines[3 + line] = replacement;  // two comment lines and the header
  const std::string path = dir.file("values.csv");
  std::ofstream out(path);
  for (const std::string& l : lines) {
    if (!l.empty()) out << l << "\n";
  }
  return path;
}

std::string analysis_error(const std::string& values) {
  try {
    studies::analyse_measured(test::plan_context(), studies::load_plan_file(kChemical), values);
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "no error";
}

}  // namespace

TEST_CASE("Measured responses: Montgomery's chemical process analysed from its published data", "[studies][plan][rsm]") {
  const studies::Plan plan = studies::load_plan_file(kChemical);
  const studies::PlanResult r = studies::analyse_measured(test::plan_context(), plan, kChemicalValues);
  REQUIRE(r.analyses.front().surface);
  const studies::SurfaceAnalysis& s = *r.analyses.front().surface;
  const std::vector<double> published{79.94, 0.995, 0.515, -1.376, -1.001, 0.250};
  for (std::size_t j = 0; j < published.size(); ++j) CHECK(s.fit.coefficients[static_cast<Eigen::Index>(j)] == Approx(published[j]).margin(5e-4));
  const Eigen::VectorXd best = studies::natural_point(plan, s.canonical.stationary_point);
  CHECK(best[0] == Approx(85.0 + 5.0 * 0.389).margin(5e-3));   // min
  CHECK(best[1] == Approx(175.0 + 5.0 * 0.306).margin(5e-3));  // F
  CHECK(s.canonical.stationary_value == Approx(80.21).margin(5e-3));
  CHECK(studies::all_hold(r.expectations));
}

TEST_CASE("Measured responses: a bad responses file is refused with its line", "[studies][plan][rsm]") {
  const test::TempDir dir;
  CHECK_THAT(analysis_error(edited_values(dir, 12, "")), Contains("run 13 (standard order) is missing: the plan has 13 runs"));
  CHECK_THAT(analysis_error(edited_values(dir, 12, "12,85,175,79.8")), Contains(":16: run 12 (standard order) again: it is on line 15"));
  CHECK_THAT(analysis_error(edited_values(dir, 0, "1,80,170,high")), Contains(":4: yield: \"high\" is not a finite number"));
  CHECK_THAT(analysis_error(edited_values(dir, 0, "1,81,170,76.5")), Contains(":4: time = 81 for run 1 (standard order), whose level is 80"));
  CHECK_THAT(analysis_error(edited_values(dir, 0, "14,80,170,76.5")), Contains("standard_order 14 is not a run of the plan (1 to 13)"));
  CHECK_THAT(analysis_error(edited_values(dir, 0, "1,80,170")), Contains(":4: 3 fields for the header's 4 columns"));
  // Run by the model, a measured response says where its values come from.
  CHECK_THAT(test::plan_refusal("name = \"m\"\n[design]\ntype = \"full\"\n[[factor]]\nname = \"t\"\nlevels = [1, 2]\n"
                                "[[response]]\nname = \"y\"\nkind = \"global_index\"\nregion = \"rw_c\"\n"),
             Contains("factor[1]: parameter: missing"));
  std::ostringstream out, err;
  CHECK(app::run_cli({"run", kChemical, "--out", dir.file("model"), "--quiet"}, out, err) == 1);
  CHECK_THAT(err.str(), Contains("is not computed: write the run sheet with `cdpr run PLAN --design-only`"));
}

TEST_CASE("Response-surface plans: the paper's optimum plans run, SR* on the field's corner", "[studies][plan][rsm]") {
  const test::TempDir dir;
  for (const char* joint : {"sr", "dr"}) {
    INFO(joint);
    std::ostringstream out, err;
    const std::string plan = std::string(CDPR_SOURCE_DIR) + "/plans/paper_optimum_" + joint + ".toml";
    const int code = app::run_cli({"run", plan, "--out", dir.file(joint), "--quiet", "--rw-spacing", "0.25"}, out, err);
    INFO(err.str());
    REQUIRE(code == 0);
    std::ifstream summary(dir.file(joint) + "/summary.json");
    const nlohmann::json doc = nlohmann::json::parse(summary);
    CHECK(doc["runs"].size() == 9u);
    const nlohmann::json& at = doc["response_surface"]["index"]["optimum"]["at"]["natural"];
    CHECK(at["h"].get<double>() >= 0.1);
    CHECK(at["r_p"].get<double>() <= 0.098);
    if (std::string(joint) == "sr") CHECK(doc["expectations_hold"] == true);
  }
}
