#pragma once
// kind = "measured": a response measured on a real robot (or anywhere), not modelled. `cdpr run
// PLAN --design-only` writes the run sheet to take to the lab; `cdpr analyze PLAN --responses
// FILE.csv` reads the values back and analyses them as `cdpr run` does its own.

#include <array>
#include <nlohmann/json_fwd.hpp>
#include <string>

#include "studies/plan/responses/response_kind.hpp"

namespace cdpr::studies {

struct MeasuredResponse {
  static constexpr const char* kKind = "measured";
  static constexpr const char* kUnit = "";  // the lab's
  static constexpr std::array<const char*, 0> kKeys = {};

  static MeasuredResponse parse(const Section& s);
  void validate(const ResponseCheck&) const {}
  /// @throws std::invalid_argument: the model cannot measure it.
  void measure(const ResponseRun& run, ResponseValues* out) const;
  nlohmann::json to_json() const;
  ResponseNeeds needs() const { return {false, false, false}; }
};

}  // namespace cdpr::studies
