// A plan's overrides (`cdpr run --points --index-rule --samples --rw-spacing`, the same
// keywords of cdpr.run_plan): each reaches what it names and nothing else, the defaults keep
// the plan's settings, and a bad one is refused with a message naming it.
#include <catch2/catch.hpp>

#include <limits>

#include "studies/plan/plan_overrides.hpp"

using namespace cdpr;
using Catch::Matchers::Contains;

namespace {

studies::Plan plan_of_every_box_response() {
  studies::Plan plan;
  plan.source = "p.toml";
  plan.rw_spacing = 0.05;
  plan.design.type = studies::DesignType::kSobol;
  plan.design.samples = 16;
  const core::AxisBox box{core::Vec3(-1.0, -1.0, 0.5), core::Vec3(1.0, 1.0, 3.0)};
  plan.responses = {{"index", studies::GlobalIndexResponse{box, {studies::IndexRule::kSurrogate, 1000, 4, 256}}},
                    {"worst", studies::MaxErrorResponse{box, 27}},
                    {"r_v", studies::RVResponse{0.05, 0.1}}};
  return plan;
}

const studies::GlobalIndexResponse& index_of(const studies::Plan& plan) {
  return std::get<studies::GlobalIndexResponse>(plan.responses[0].settings);
}
const studies::MaxErrorResponse& worst_of(const studies::Plan& plan) {
  return std::get<studies::MaxErrorResponse>(plan.responses[1].settings);
}

}  // namespace

TEST_CASE("Plan overrides: each reaches what it names, the defaults keep the plan's", "[studies][plan][overrides]") {
  studies::Plan plan = plan_of_every_box_response();
  studies::apply_overrides({}, &plan);
  CHECK(index_of(plan).index.points == 1000);
  CHECK(index_of(plan).index.rule == studies::IndexRule::kSurrogate);
  CHECK(worst_of(plan).points == 27);
  CHECK(plan.design.samples == 16);
  CHECK(plan.rw_spacing == 0.05);

  studies::apply_overrides({64, "grid", 8, 0.25, "exhaustive"}, &plan);
  CHECK(index_of(plan).index.points == 64);
  CHECK(index_of(plan).index.rule == studies::IndexRule::kGrid);
  CHECK(index_of(plan).index.cells == 4);  // the surrogate's resolution is left as it was
  CHECK(worst_of(plan).points == 64);
  CHECK(plan.design.samples == 8);
  CHECK(plan.rw_spacing == 0.25);
  CHECK(plan.rw_search == studies::RwSearch::kExhaustive);
  CHECK(std::get<studies::RVResponse>(plan.responses[2].settings).cell == 0.1);

  studies::apply_overrides({0, "fast"}, &plan);
  CHECK(index_of(plan).index.rule == studies::IndexRule::kSurrogate);
  CHECK(index_of(plan).index.points == 64);
}

TEST_CASE("Plan overrides: a bad one is refused, naming it and what is allowed", "[studies][plan][overrides]") {
  studies::Plan plan = plan_of_every_box_response();
  CHECK_THROWS_WITH(studies::apply_overrides({0, "gaus"}, &plan), Contains("\"gaus\" is not one of grid, surrogate, fast"));
  studies::PlanOverrides samples;
  samples.samples = 1;
  samples.samples_option = "--samples";
  CHECK_THROWS_WITH(studies::apply_overrides(samples, &plan), Contains("--samples = 1 must be between 2 and 1048576"));
  CHECK_THROWS_WITH(studies::apply_overrides({0, "", 0, -0.1}, &plan), Contains("rw_spacing = -0.1 m must be >= 0"));
  CHECK_THROWS_WITH(studies::apply_overrides({0, "", 0, std::numeric_limits<double>::infinity()}, &plan),
                    Contains("rw_spacing = inf m must be >= 0"));
  CHECK_THROWS_WITH(studies::apply_overrides({0, "", 0, 0.0, "every"}, &plan),
                    Contains("RW_max search \"every\" is not one of columns, exhaustive"));
  CHECK_THROWS(studies::apply_overrides({64, "grid", 8, -1.0}, &plan));
  CHECK(index_of(plan).index.points == 1000);  // a refused override changes nothing
  CHECK(index_of(plan).index.rule == studies::IndexRule::kSurrogate);
  CHECK(plan.design.samples == 16);
  plan.design.type = studies::DesignType::kFull;
  samples.samples = 4;
  CHECK_THROWS_WITH(studies::apply_overrides(samples, &plan),
                    Contains("--samples applies to sobol, morris and lhs designs; p.toml is full"));
}
