#pragma once
// kind = "max_error": the largest error over a regular grid of a box, m.

#include <array>
#include <cstddef>
#include <nlohmann/json_fwd.hpp>

#include "core/workspace/workspace.hpp"
#include "studies/evaluation/error_measure.hpp"
#include "studies/plan/responses/response_kind.hpp"

namespace cdpr::studies {

struct MaxErrorResponse {
  static constexpr const char* kKind = "max_error";
  static constexpr std::array<const char*, 3> kKeys = {"region", "points", "of"};

  core::AxisBox box;           ///< region = { min, max }
  std::size_t points = 8000;   ///< N: ceil(N^(1/3)) nodes per axis
  ErrorMeasure of = ErrorMeasure::kPosition;  ///< the largest of which error

  static MaxErrorResponse parse(const Section& s);
  void validate(const ResponseCheck& check) const;
  /// NaN when no node is feasible.
  void measure(const ResponseRun& run, ResponseValues* out) const;
  nlohmann::json to_json() const;
  /// points.
  void apply(const ResponseOverrides& overrides);

 private:
  IndexSettings grid() const { return {IndexRule::kGrid, points}; }
};

}  // namespace cdpr::studies
