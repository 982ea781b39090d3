#pragma once
// kind = "compensated_error_at": the mean pose error over a list of poses of a controller that
// commands the compensated lengths of the run's robot (docs/compensation.md) while the robot
// is the truth (truth_model.hpp): zero with no truth, the error a wrong model leaves otherwise.

#include <array>
#include <nlohmann/json_fwd.hpp>
#include <vector>

#include "core/robot/robot.hpp"
#include "studies/evaluation/error_measure.hpp"
#include "studies/plan/responses/response_kind.hpp"
#include "studies/plan/responses/truth_model.hpp"

namespace cdpr::studies {

struct CompensatedErrorAtResponse {
  static constexpr const char* kKind = "compensated_error_at";
  static constexpr std::array<const char*, 5> kKeys = {"points", "of", "truth", "truth_samples", "truth_seed"};

  std::vector<core::Vec3> poses;              ///< points = [[x, y, z], ...]
  ErrorMeasure of = ErrorMeasure::kPosition;  ///< which error
  TruthModel truth;

  static CompensatedErrorAtResponse parse(const Section& s);
  void validate(const ResponseCheck& check) const;
  /// The mean over every feasible (truth, pose) pair; NaN when none. Pairs without a command
  /// or whose equilibrium in the truth is not feasible are counted in the run's log.
  void measure(const ResponseRun& run, ResponseValues* out) const;
  nlohmann::json to_json() const;
};

}  // namespace cdpr::studies
