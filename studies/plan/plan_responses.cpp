#include "studies/plan/plan_responses.hpp"

#include <fmt/format.h>

#include <limits>
#include <nlohmann/json.hpp>

#include "studies/plan/expression.hpp"
#include "studies/plan/responses/settings_json.hpp"

namespace cdpr::studies {

namespace {

// The numeric factors, the first variables of every expression; `values` holds a run's
// value of every factor (NaN for a categorical one), or is null while validating.
ExpressionScope factor_scope(const Plan& plan, const std::vector<double>* values) {
  ExpressionScope scope;
  for (std::size_t f = 0; f < plan.factors.size(); ++f) {
    if (plan.factors[f].categorical()) continue;
    scope.names.push_back(plan.factors[f].name);
    if (values) scope.values.push_back((*values)[f]);
  }
  return scope;
}

// The names of a response's values as the expressions after it use them.
void add_to_scope(const PlanResponse& response, ExpressionScope* scope) {
  for (const std::string& v : response.value_names()) scope->names.push_back(expression_variable(v));
}

}  // namespace

ResponseValues measure_responses(const StudyContext& ctx, const Plan& plan, const PlanDomain& domain,
                                 const Workspace& workspace, const std::string& tag, const std::vector<double>& factors) {
  ResponseValues measured;
  ExpressionScope scope = factor_scope(plan, &factors);
  for (const PlanResponse& r : plan.responses) {
    const std::size_t first = measured.values.size();
    r.measure({ctx, domain, workspace, tag + "_" + r.name, scope}, &measured);
    measured.errors.resize(measured.values.size(), std::numeric_limits<double>::quiet_NaN());  // no estimate
    add_to_scope(r, &scope);
    scope.values.insert(scope.values.end(), measured.values.begin() + static_cast<std::ptrdiff_t>(first),
                        measured.values.end());
  }
  return measured;
}

void validate_responses(const StudyContext& ctx, const Plan& plan) {
  ExpressionScope scope = factor_scope(plan, nullptr);
  for (const PlanResponse& r : plan.responses) {
    r.validate({ctx, plan.source, fmt::format("response \"{}\"", r.name), scope});
    add_to_scope(r, &scope);
  }
}

std::string responses_key(const Plan& plan, const std::optional<core::AxisBox>& rw_c) {
  nlohmann::json key = {{"rw_max", json_of(WorkspaceSettings{plan.rw_spacing, plan.rw_shape, plan.rw_search})},
                        {"rw_c", rw_c ? json_of(*rw_c) : nlohmann::json()},
                        {"responses", nlohmann::json::array()}};
  for (const PlanResponse& r : plan.responses) key["responses"].push_back(r.to_json());
  return key.dump();
}

}  // namespace cdpr::studies
