// The compensated responses of plans (compensated_error_at, compensated_global_index): the
// exact model leaves no error, a wrong E leaves an error that grows linearly with how wrong it
// is and stays below the uncompensated one, the bits do not depend on the threads, and a bad
// truth is refused with its location.
#include <catch2/catch.hpp>

#include <cmath>
#include <string>

#include "studies/plan/plan_file.hpp"
#include "studies/plan/plan_run.hpp"
#include "tests/temp_dir.hpp"

using namespace cdpr;
using Catch::Matchers::Contains;

namespace {

studies::StudyContext compensation_context(const std::string& out, int threads = 0) {
  studies::StudyContext ctx;
  ctx.robot = core::preset_robot("cdpr4");
  ctx.out_dir = out;
  ctx.engine.threads = threads;
  return ctx;
}

// A 2 x 2 factorial (joint x h) with the uncompensated and the compensated errors at three
// poses and the compensated index over a box; `truth` is appended to both compensated ones.
std::string compensated_plan(const std::string& truth) {
  return R"(name = "compensated"
robot = "cdpr4"
[design]
type = "full"
[[factor]]
name = "joint"
parameter = "pulley.joint"
levels = ["sr", "dr"]
[[factor]]
name = "h"
parameter = "pulley.lever_arm"
levels = [0.1, 0.15]
[[response]]
name = "standard"
kind = "mean_error_at"
points = [[0.5, -0.3, 1.5], [-1.0, 0.5, 2.5], [0.2, 0.9, 3.0]]
[[response]]
name = "compensated"
kind = "compensated_error_at"
points = [[0.5, -0.3, 1.5], [-1.0, 0.5, 2.5], [0.2, 0.9, 3.0]]
)" + truth + R"(
[[response]]
name = "index"
kind = "compensated_global_index"
region = { min = [-1.0, -1.0, 1.0], max = [1.0, 1.0, 3.0] }
points = 27
)" + truth + "\n";
}

std::string truth_of_E(double low, double high, int samples) {
  return "truth_samples = " + std::to_string(samples) + "\n[response.truth]\n\"cable.young_modulus\" = { type = \"uniform\", low = " +
         std::to_string(low) + ", high = " + std::to_string(high) + " }";
}

studies::PlanResult run_compensated(const std::string& text, const std::string& out, int threads = 0) {
  return studies::run_plan(compensation_context(out, threads), studies::parse_plan(text, "compensated.toml"));
}

}  // namespace

TEST_CASE("Compensated responses: the exact model leaves no error, the standard command millimetres",
          "[studies][plan][compensation]") {
  const test::TempDir dir;
  const studies::PlanResult r = run_compensated(compensated_plan(""), dir.file("exact"));
  REQUIRE(r.runs.size() == 4);
  REQUIRE(r.value_names == std::vector<std::string>{"standard", "compensated", "index"});
  for (const studies::PlanRun& run : r.runs) {
    INFO(run.levels[0] << " h = " << run.levels[1]);
    CHECK(run.values[0] > 1e-3);
    CHECK(run.values[1] <= 1e-9);
    CHECK(run.values[2] <= 1e-9);
  }
}

TEST_CASE("Compensated responses: a wrong E leaves an error linear in how wrong it is, below the standard one",
          "[studies][plan][compensation]") {
  const test::TempDir dir;
  const double E = 102.2e9;
  const studies::PlanResult narrow = run_compensated(compensated_plan(truth_of_E(E * 0.99, E * 1.01, 8)), dir.file("narrow"));
  const studies::PlanResult wide = run_compensated(compensated_plan(truth_of_E(E * 0.98, E * 1.02, 8)), dir.file("wide"));
  const studies::PlanResult band = run_compensated(compensated_plan(truth_of_E(67.2e9, 137.2e9, 8)), dir.file("band"), 1);
  const studies::PlanResult band2 = run_compensated(compensated_plan(truth_of_E(67.2e9, 137.2e9, 8)), dir.file("band2"), 2);
  for (std::size_t i = 0; i < 4; ++i) {
    INFO("run " << i);
    const std::vector<double>& n = narrow.runs[i].values;
    const std::vector<double>& w = wide.runs[i].values;
    const std::vector<double>& b = band.runs[i].values;
    CHECK(n[1] > 1e-7);
    // The same Latin hypercube: every drawn E is twice as far from the model's, and so, to
    // first order, is every pose.
    CHECK(w[1] / n[1] == Approx(2.0).epsilon(0.03));
    CHECK(w[2] / n[2] == Approx(2.0).epsilon(0.03));
    CHECK(b[1] < b[0]);
    CHECK(b[1] > w[1]);
    // Whatever the thread count, the same bits.
    CHECK(band2.runs[i].values == b);
  }
}

TEST_CASE("Compensated responses: a bad truth is refused with its location", "[studies][plan][compensation]") {
  auto error = [](const std::string& truth) {
    try {
      const studies::Plan plan = studies::parse_plan(compensated_plan(truth), "bad.toml");
      studies::validate_plan(compensation_context("/nonexistent"), plan);
    } catch (const std::invalid_argument& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  CHECK_THAT(error("[response.truth]\n\"cable.young_modulos\" = { type = \"uniform\", low = 1e9, high = 2e9 }"),
             Contains("cable.young_modulus"));
  CHECK_THAT(error("[response.truth]\n\"pulley.joint\" = { type = \"uniform\", low = 0, high = 1 }"),
             Contains("truth: pulley.joint is a choice among labels"));
  CHECK_THAT(error("[response.truth]\n\"model.min_tension\" = { type = \"uniform\", low = 0, high = 1 }"),
             Contains("is a model option"));
  CHECK_THAT(error("[response.truth]\n\"platform_mass\" = { type = \"uniform\", low = 2, high = 1 }"),
             Contains("bad.toml:") && Contains("truth.platform_mass"));
  CHECK_THAT(error("truth = 3"), Contains("truth: must be a table"));
  CHECK_THAT(error("truth_samples = 0"), Contains("truth_samples: 0 must be at least 1"));
}
