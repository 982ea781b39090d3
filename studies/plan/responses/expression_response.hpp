#pragma once
// kind = "expression": a formula (muParser) of the numeric factors and the values of the
// responses listed before it.

#include <array>
#include <nlohmann/json_fwd.hpp>
#include <string>

#include "studies/plan/responses/response_kind.hpp"

namespace cdpr::studies {

struct ExpressionResponse {
  static constexpr const char* kKind = "expression";
  static constexpr const char* kUnit = "";  // whatever its formula gives
  static constexpr std::array<const char*, 1> kKeys = {"expression"};

  std::string expression;  ///< muParser syntax over factor and value names (expression.hpp)

  static ExpressionResponse parse(const Section& s);
  /// Parses the formula over the names it may use.
  void validate(const ResponseCheck& check) const;
  void measure(const ResponseRun& run, ResponseValues* out) const;
  nlohmann::json to_json() const;
  ResponseNeeds needs() const { return {false, false, false}; }
};

}  // namespace cdpr::studies
