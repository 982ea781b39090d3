// Properties of a plan's results: its values do not depend on the thread count or on the
// randomised run order, and its effects are the least-squares fit of its values.
#include <catch2/catch.hpp>

#include <cstring>

#include "doe/effects.hpp"
#include "studies/plan/plan_file.hpp"
#include "studies/plan/plan_run.hpp"

using namespace cdpr;

namespace {

std::string plan_text(int seed) {
  return "name = \"properties\"\nrobot = \"cdpr4\"\n[rw_max]\nspacing = 0.25\n[design]\ntype = \"full\"\nseed = " +
         std::to_string(seed) + R"(
[[factor]]
name = "J"
parameter = "pulley.joint"
levels = ["sr", "dr"]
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
[[response]]
name = "rw_max"
kind = "rw_max_volume"
)";
}

studies::PlanResult run(int seed, int threads) {
  studies::StudyContext ctx;
  ctx.robot = core::preset_robot("cdpr4");
  ctx.engine.threads = threads;
  return studies::run_plan(ctx, studies::parse_plan(plan_text(seed), "properties.toml"));
}

}  // namespace

TEST_CASE("Plan properties: the same values for any thread count and run order, and effects = least squares", "[studies][plan][properties]") {
  const studies::PlanResult a = run(1, 1), b = run(12345, 2);
  REQUIRE(a.runs.size() == 8);
  bool orders_differ = false;
  for (std::size_t i = 0; i < a.runs.size(); ++i) {
    orders_differ = orders_differ || a.runs[i].run_order != b.runs[i].run_order;
    REQUIRE(a.runs[i].values.size() == b.runs[i].values.size());
    INFO("run " << i + 1);
    CHECK(std::memcmp(a.runs[i].values.data(), b.runs[i].values.data(), a.runs[i].values.size() * sizeof(double)) == 0);
  }
  CHECK(orders_differ);  // the seeds did randomise the run order differently
  for (std::size_t v = 0; v < a.value_names.size(); ++v) {
    Eigen::VectorXd y(static_cast<Eigen::Index>(a.runs.size()));
    for (std::size_t i = 0; i < a.runs.size(); ++i) y[static_cast<Eigen::Index>(i)] = a.runs[i].values[v];
    const doe::EffectTable fit = doe::least_squares_effects(*a.design->two_level, y);
    const doe::EffectTable& reported = *a.analyses[v].effects;
    REQUIRE(fit.effects.size() == reported.effects.size());
    for (std::size_t e = 0; e < fit.effects.size(); ++e) {
      INFO(a.value_names[v] << " " << reported.effects[e].label);
      CHECK(reported.effects[e].label == fit.effects[e].label);
      CHECK(reported.effects[e].value == Approx(fit.effects[e].value).epsilon(1e-10).margin(1e-12 * y.cwiseAbs().maxCoeff()));
    }
  }
}
