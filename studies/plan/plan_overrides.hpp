#pragma once
// A plan's settings overridden for a quick look: `cdpr run PLAN --points N --index-rule R
// --samples S --rw-spacing D --rw-search R` and cdpr.run_plan(path, points=..., index_rule=..., ...).

#include <cstddef>
#include <string>

#include "studies/plan/plan.hpp"

namespace cdpr::studies {

/// Each override left at its default keeps the plan's setting.
struct PlanOverrides {
  std::size_t points = 0;   ///< N of every global index and max_error grid (0: the plan's)
  std::string index_rule;   ///< rule of every global index: grid, surrogate or fast ("": the plan's)
  std::size_t samples = 0;  ///< a sampling design's samples (0: the plan's)
  double rw_spacing = 0.0;  ///< grid of every RW_max search, m (0: the plan's)
  std::string rw_search;    ///< how every RW_max search finds its nodes: columns or exhaustive ("": the plan's)
  std::string samples_option = "samples";  ///< how the caller spells samples, for its message
};

/// Applies the overrides to the plan, or none of them (validate_plan checks the result
/// against the robot).
/// @throws std::invalid_argument for samples of a factorial design or out of [2,
///         kMaxPlanSamples], an unknown index rule or RW_max search (naming the choices), a
///         negative or non-finite spacing.
void apply_overrides(const PlanOverrides& overrides, Plan* plan);

}  // namespace cdpr::studies
