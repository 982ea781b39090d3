#pragma once
// kind = "compensated_global_index": the global index (the mean pose error over the grid of a
// region, RW_C or a box; the grid rule) of a controller that commands the compensated lengths
// of the run's robot while the robot is the truth (truth_model.hpp).

#include <array>
#include <nlohmann/json_fwd.hpp>
#include <optional>

#include "core/workspace/workspace.hpp"
#include "studies/evaluation/error_measure.hpp"
#include "studies/plan/responses/response_kind.hpp"
#include "studies/plan/responses/truth_model.hpp"

namespace cdpr::studies {

struct CompensatedGlobalIndexResponse {
  static constexpr const char* kKind = "compensated_global_index";
  static constexpr std::array<const char*, 6> kKeys = {"region", "points", "of", "truth", "truth_samples", "truth_seed"};

  std::optional<core::AxisBox> box;           ///< region = { min, max }; nullopt: over RW_C
  std::size_t points = 1000;                  ///< N of the grid (n^3 >= N nodes)
  ErrorMeasure of = ErrorMeasure::kPosition;
  TruthModel truth;

  static CompensatedGlobalIndexResponse parse(const Section& s);
  void validate(const ResponseCheck& check) const;
  /// The mean over every feasible (truth, node) pair; NaN when none (failures logged).
  void measure(const ResponseRun& run, ResponseValues* out) const;
  nlohmann::json to_json() const;
  ResponseNeeds needs() const { return {true, !box, false}; }
  /// points.
  void apply(const ResponseOverrides& overrides);
};

}  // namespace cdpr::studies
