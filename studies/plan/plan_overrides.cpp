#include "studies/plan/plan_overrides.hpp"

#include <fmt/format.h>

#include <cmath>
#include <stdexcept>

namespace cdpr::studies {

namespace {

void require_applicable(const PlanOverrides& overrides, const Plan& plan) {
  if (overrides.samples > 0 && !plan.design.sampling()) {
    throw std::invalid_argument(fmt::format("{} applies to sobol, morris and lhs designs; {} is {}",
                                            overrides.samples_option, plan.source, to_string(plan.design.type)));
  }
  if (overrides.samples > 0 && (overrides.samples < 2 || overrides.samples > kMaxPlanSamples)) {
    throw std::invalid_argument(fmt::format("{} = {} must be between 2 and {}", overrides.samples_option,
                                            overrides.samples, kMaxPlanSamples));
  }
  if (!(overrides.rw_spacing >= 0.0) || !std::isfinite(overrides.rw_spacing)) {
    throw std::invalid_argument(fmt::format("rw_spacing = {} m must be >= 0 (0: the plan's)", overrides.rw_spacing));
  }
}

}  // namespace

void apply_overrides(const PlanOverrides& overrides, Plan* plan) {
  require_applicable(overrides, *plan);
  ResponseOverrides responses{overrides.points, std::nullopt};
  if (!overrides.index_rule.empty()) responses.index_rule = parse_index_rule(overrides.index_rule);
  const RwSearch search = overrides.rw_search.empty() ? plan->rw_search : parse_rw_search(overrides.rw_search);
  // Nothing has changed before here: a refused override leaves the plan as it was.
  for (PlanResponse& r : plan->responses) r.apply(responses);
  if (overrides.samples > 0) plan->design.samples = overrides.samples;
  if (overrides.rw_spacing > 0.0) plan->rw_spacing = overrides.rw_spacing;
  plan->rw_search = search;
}

}  // namespace cdpr::studies
