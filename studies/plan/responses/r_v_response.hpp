#pragma once
// kind = "r_v": R_V(limit) = V_L / V_T, the share of the frame's volume (in cells) whose
// error is at most the limit.

#include <array>
#include <nlohmann/json_fwd.hpp>

#include "studies/evaluation/error_measure.hpp"
#include "studies/plan/responses/response_kind.hpp"
#include "studies/volume/volume_rule.hpp"

namespace cdpr::studies {

struct VolumeSettings;

struct RVResponse {
  static constexpr const char* kKind = "r_v";
  static constexpr const char* kUnit = "1";  // V_L / V_T
  static constexpr std::array<const char*, 4> kKeys = {"limit", "cell", "of", "rule"};

  double limit = 0.05;  ///< the error limit, m (of = orientation: rad)
  double cell = 0.1;    ///< the cell side, m
  ErrorMeasure of = ErrorMeasure::kPosition;  ///< which error the limit bounds
  VolumeRule rule = VolumeRule::kAdaptive;    ///< "adaptive" or "count" (studies/volume/volume_rule.hpp)

  static RVResponse parse(const Section& s);
  void validate(const ResponseCheck& check) const;
  void measure(const ResponseRun& run, ResponseValues* out) const;
  nlohmann::json to_json() const;

 private:
  VolumeSettings volume() const;
};

}  // namespace cdpr::studies
