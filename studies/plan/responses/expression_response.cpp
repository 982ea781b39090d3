#include "studies/plan/responses/expression_response.hpp"

#include <fmt/format.h>

#include <nlohmann/json.hpp>

#include "core/support/field_count.hpp"
#include "studies/plan/expression.hpp"
#include "studies/plan/plan_section.hpp"
#include "studies/plan/responses/response_context.hpp"

namespace cdpr::studies {

ExpressionResponse ExpressionResponse::parse(const Section& s) { return {s.text("expression")}; }

void ExpressionResponse::validate(const ResponseCheck& check) const {
  try {
    Expression(expression, check.scope.names);
  } catch (const std::invalid_argument& e) {
    throw std::invalid_argument(fmt::format("{}: {}: {} (it may use the numeric factors and the responses listed "
                                            "before it)", check.source, check.what, e.what()));
  }
}

void ExpressionResponse::measure(const ResponseRun& run, ResponseValues* out) const {
  out->values.push_back(Expression(expression, run.scope.names).evaluate(run.scope.values));
}

static_assert(core::field_count<ExpressionResponse>() == 1, "ExpressionResponse::to_json: write every field");
nlohmann::json ExpressionResponse::to_json() const { return {{"expression", expression}}; }

}  // namespace cdpr::studies
