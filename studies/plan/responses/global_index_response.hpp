#pragma once
// kind = "global_index": the mean error over the points of a region, the paper's eq. (15),
// over RW_C or a box, by the grid or the surrogate rule.

#include <array>
#include <nlohmann/json_fwd.hpp>
#include <optional>

#include "core/workspace/workspace.hpp"
#include "studies/index/index_settings.hpp"
#include "studies/evaluation/error_measure.hpp"
#include "studies/plan/responses/response_kind.hpp"

namespace cdpr::studies {

struct GlobalIndexResponse {
  static constexpr const char* kKind = "global_index";
  static constexpr std::array<const char*, 6> kKeys = {"region", "points", "rule", "cells", "samples", "of"};

  std::optional<core::AxisBox> box;             ///< region = { min, max }; nullopt: over RW_C
  IndexSettings index{IndexRule::kGrid, 8000};  ///< its rule and resolution
  ErrorMeasure of = ErrorMeasure::kPosition;    ///< the mean of which error

  static GlobalIndexResponse parse(const Section& s);
  void validate(const ResponseCheck& check) const;
  /// The index, with its estimated error and the poses it solved.
  void measure(const ResponseRun& run, ResponseValues* out) const;
  nlohmann::json to_json() const;
  ResponseNeeds needs() const { return {true, !box, false}; }
  /// points and index_rule.
  void apply(const ResponseOverrides& overrides);
};

}  // namespace cdpr::studies
