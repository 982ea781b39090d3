#pragma once
// kind = "errors_at": the error at each of a list of poses, one value a pose (NAME[1], ...).

#include <array>
#include <nlohmann/json_fwd.hpp>
#include <string>
#include <vector>

#include "core/robot/robot.hpp"
#include "studies/evaluation/error_measure.hpp"
#include "studies/plan/responses/response_kind.hpp"

namespace cdpr::studies {

struct ErrorsAtResponse {
  static constexpr const char* kKind = "errors_at";
  static constexpr std::array<const char*, 2> kKeys = {"points", "of"};

  std::vector<core::Vec3> poses;  ///< points = [[x, y, z], ...]
  ErrorMeasure of = ErrorMeasure::kPosition;  ///< which error

  static ErrorsAtResponse parse(const Section& s);
  void validate(const ResponseCheck& check) const;
  /// NaN at an infeasible pose.
  void measure(const ResponseRun& run, ResponseValues* out) const;
  nlohmann::json to_json() const;
  /// NAME[1], NAME[2], ...: one a pose.
  std::vector<std::string> value_names(const std::string& name) const;
};

}  // namespace cdpr::studies
