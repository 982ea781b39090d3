#pragma once
// kind = "rw_max_volume": the volume of the run's RW_max, m^3 (0 when it has none).

#include <array>
#include <nlohmann/json_fwd.hpp>

#include "studies/plan/responses/response_kind.hpp"

namespace cdpr::studies {

struct RwMaxVolumeResponse {
  static constexpr const char* kKind = "rw_max_volume";
  static constexpr const char* kUnit = "m^3";
  static constexpr std::array<const char*, 0> kKeys = {};

  static RwMaxVolumeResponse parse(const Section& s);
  /// The RW_max search is checked with the plan's [rw_max] (validate_plan).
  void validate(const ResponseCheck& check) const;
  void measure(const ResponseRun& run, ResponseValues* out) const;
  nlohmann::json to_json() const;
  ResponseNeeds needs() const { return {true, false, true}; }
};

}  // namespace cdpr::studies
