#pragma once
// kind = "mean_error_at": the mean error over a list of poses, the feasible ones.

#include <array>
#include <nlohmann/json_fwd.hpp>
#include <vector>

#include "core/robot/robot.hpp"
#include "studies/evaluation/error_measure.hpp"
#include "studies/plan/responses/response_kind.hpp"

namespace cdpr::studies {

struct MeanErrorAtResponse {
  static constexpr const char* kKind = "mean_error_at";
  static constexpr std::array<const char*, 2> kKeys = {"points", "of"};

  std::vector<core::Vec3> poses;  ///< points = [[x, y, z], ...]
  ErrorMeasure of = ErrorMeasure::kPosition;  ///< which error

  static MeanErrorAtResponse parse(const Section& s);
  void validate(const ResponseCheck& check) const;
  /// NaN when no pose is feasible.
  void measure(const ResponseRun& run, ResponseValues* out) const;
  nlohmann::json to_json() const;
};

}  // namespace cdpr::studies
