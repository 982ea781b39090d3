// The paper's design of experiments (§4.1-4.2) at reduced resolution: the plan, the effects
// against the responses, RW_C inside every RW_max, the claims of Fig. 15-16.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <iomanip>
#include <map>
#include <regex>
#include <set>
#include <sstream>
#include <vector>

#include "doe/lenth.hpp"
#include "paper/claims.hpp"
#include "paper/doe_output.hpp"
#include "paper/doe_study.hpp"
#include "paper/paper_plan.hpp"
#include "tests/temp_dir.hpp"

using namespace cdpr;
using Catch::Matchers::Contains;

namespace {

const paper::DoeResult& small_doe() {
  static const test::TempDir dir;
  static const paper::DoeResult result = [] {
    studies::StudyContext ctx;
    ctx.robot = core::preset_robot("cdpr4");
    ctx.out_dir = dir.path().string();
    return paper::run_paper_doe(ctx, {{studies::IndexRule::kGrid, 1000}, {0.25}});
  }();
  return result;
}

}  // namespace

TEST_CASE("Paper DOE at small N: Table 2's tests, effects from the responses, RW_C", "[paper][doe]") {
  const paper::DoeResult& doe = small_doe();
  REQUIRE(doe.tests.size() == 8);
  // Table 2: test 1 is SR, h and r_p low; test 7 DR, h high, r_p low.
  CHECK(doe.test(1).robot.pulley.joint == core::Joint::kSR);
  CHECK(doe.test(1).robot.pulley.lever_arm == 0.100);
  CHECK(doe.test(7).robot.pulley.joint == core::Joint::kDR);
  CHECK(doe.test(7).robot.pulley.lever_arm == 0.150);
  CHECK(doe.test(7).robot.pulley.radius == 0.035);
  CHECK(doe.test(2).robot.pulley.radius == 0.098);
  // Effects are differences of means: reconstruct the joint's from the responses.
  double dr = 0.0, sr = 0.0;
  for (const paper::PlanTest& t : doe.tests) (t.robot.pulley.joint == core::Joint::kDR ? dr : sr) += t.index / 4;
  CHECK(doe.effects.at("J") == Approx(dr - sr).epsilon(1e-12));
  CHECK(doe.effects.size() == 7);
  // RW_C is inside every RW_max.
  for (const paper::PlanTest& t : doe.tests) {
    for (int k = 0; k < 3; ++k) {
      CHECK(doe.runs.rw_c.min[k] >= t.rw_max.min[k] - 1e-12);
      CHECK(doe.runs.rw_c.max[k] <= t.rw_max.max[k] + 1e-12);
    }
  }
  paper::PaperResults results;
  results.doe = &doe;
  for (const paper::TestedClaim& c : paper::test_claims(results, paper::ClaimScope::kDoe)) {
    INFO(c.outcome.name << ": " << c.outcome.detail);
    if (c.asserted()) CHECK(c.outcome.holds);
  }
}

TEST_CASE("Paper DOE: Fig. 16 is a Pareto chart of the effects with Lenth's ME and SME", "[paper][doe]") {
  const paper::DoeResult& doe = small_doe();
  const test::TempDir dir;
  studies::StudyContext ctx;
  ctx.out_dir = dir.path().string();
  const nlohmann::json summary = paper::doe_summary_json(doe, {});
  paper::write_doe(ctx, doe, summary, {});
  // The bars: every effect once, in mm, by |effect| descending.
  std::ifstream data(dir.file("fig16_effects.dat"));
  std::string header;
  std::getline(data, header);
  std::map<std::string, double> bars;
  std::vector<double> magnitudes;
  std::size_t rank = 0;
  double magnitude = 0.0, value = 0.0;
  std::string label;
  while (data >> rank >> magnitude >> value >> std::quoted(label)) {
    CHECK(rank == magnitudes.size() + 1);
    CHECK(magnitude == std::abs(value));
    magnitudes.push_back(magnitude);
    bars[label] = value;
  }
  CHECK(std::is_sorted(magnitudes.rbegin(), magnitudes.rend()));
  REQUIRE(bars.size() == doe.runs.effects.effects.size());
  for (const doe::EffectEstimate& e : doe.runs.effects.effects) CHECK(bars.at(e.label) == Approx(e.value * 1e3).epsilon(1e-9));
  // The two vertical lines at Lenth's ME and SME of these effects (summary.json's "lenth"), in mm.
  std::ifstream script_file(dir.file("fig16_effects.gp"));
  std::stringstream script;
  script << script_file.rdbuf();
  const std::string text = script.str();
  const std::regex vertical(R"(set arrow from ([-+.0-9e]+), graph 0 to \1, graph 1)");
  std::vector<double> lines;
  for (auto it = std::sregex_iterator(text.begin(), text.end(), vertical); it != std::sregex_iterator(); ++it) {
    lines.push_back(std::stod((*it)[1]));
  }
  const doe::LenthResult lenth = doe::lenth_analysis(doe.runs.effects.values());
  REQUIRE(lines.size() == 2);
  CHECK(lenth.me > 0.0);
  CHECK(summary["lenth"]["me"] == lenth.me);
  CHECK(lines[0] == Approx(lenth.me * 1e3).epsilon(1e-9));
  CHECK(lines[1] == Approx(lenth.sme * 1e3).epsilon(1e-9));
  CHECK_THAT(text, Contains("Lenth ME = ") && Contains("SME = "));
}

TEST_CASE("Paper DOE: a flipped effect rebuilds the responses, flipping back restores them", "[paper][doe]") {
  paper::DoeResult doe = small_doe();
  paper::flip_effect("J:r_p", &doe);
  CHECK(doe.effects.at("J:r_p") == -small_doe().effects.at("J:r_p"));
  paper::flip_effect("J:r_p", &doe);
  for (const paper::PlanTest& t : doe.tests) {
    CHECK(t.index == Approx(small_doe().test(t.test).index).margin(1e-12));
  }
  CHECK_THROWS_WITH(paper::flip_effect("K", &doe), Contains("--flip-effect \"K\" is not an effect of the plan"));
}

TEST_CASE("Paper plan: Table 2 numbering from the levels", "[paper][doe]") {
  const studies::RobotExperiment experiment = paper::paper_experiment(core::preset_robot("cdpr4"));
  const doe::FactorialPlan& plan = experiment.plan.plan();
  std::set<int> numbers;
  for (std::size_t run = 0; run < plan.run_count(); ++run) {
    const int test = paper::paper_test_number(plan, run);
    numbers.insert(test);
    // Tests 1-4 are SR, 5-8 DR; within a joint r_p varies fastest, then h.
    CHECK((test >= 5) == (plan.label(run, plan.factor_index("J")) == "dr"));
    CHECK(((test - 1) % 2 == 1) == (plan.value(run, plan.factor_index("r_p")) == 0.098));
    CHECK((((test - 1) / 2) % 2 == 1) == (plan.value(run, plan.factor_index("h")) == 0.150));
  }
  CHECK(numbers.size() == 8);
  CHECK(paper::first_test_of(core::Joint::kSR) == 1);
  CHECK(paper::first_test_of(core::Joint::kDR) == 5);
  CHECK_THROWS_WITH(studies::index_grid(core::AxisBox{core::Vec3::Zero(), core::Vec3::Ones()}, 3),
                    Contains("--points = 3 must be at least 8"));
  const auto grid = studies::index_grid(core::AxisBox{core::Vec3::Zero(), core::Vec3::Ones()}, 250000);
  CHECK(grid.n == std::array<int, 3>{63, 63, 63});
}
