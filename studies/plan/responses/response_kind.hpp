#pragma once
// What a response kind of a plan is. A kind is one aggregate struct of its settings
// (responses/<kind>_response.hpp) with
//
//   static constexpr const char* kKind;      its name in plan files: kind = "global_index"
//   static constexpr std::array<const char*, N> kKeys;  its keys besides name and kind
//   static T parse(const Section& s);        reads them (plan_section.hpp), errors located
//   void validate(const ResponseCheck&) const;  against the robot's frame and memory budget
//   void measure(const ResponseRun&, ResponseValues*) const;  appends its values at a run
//   nlohmann::json to_json() const;          every field (the stage-cache key), guarded by
//                                            static_assert(core::field_count<T>() == N)
//   static constexpr const char* kUnit;      its values' unit ("m^3"; "" if unknown), or a
//                                            member `ErrorMeasure of` (m or rad) instead
//
// and, where the default does not fit, `value_names(const std::string& name) const` (one
// value, `name`), `ResponseNeeds needs() const` (a robot, no RW_max) and
// `void apply(const ResponseOverrides&)` (no override applies). ResponseCheck, ResponseRun
// and ResponseValues: response_context.hpp.
// The kinds are listed once, in plan_response.hpp's ResponseSettings.

#include <cstddef>
#include <optional>

#include "studies/index/index_settings.hpp"

namespace cdpr::studies {

class Section;
struct ResponseCheck;
struct ResponseRun;
struct ResponseValues;

/// What a kind needs besides its settings.
struct ResponseNeeds {
  bool robot = true;    ///< measures the run's robot (an expression does not)
  bool rw_c = false;    ///< RW_C: every run's RW_max before any response (factorial designs)
  bool rw_max = false;  ///< the run's own RW_max
};

/// The overrides of a plan (plan_overrides.hpp) that reach its responses.
struct ResponseOverrides {
  std::size_t points = 0;                ///< N of every grid over a box (0: the plan's)
  std::optional<IndexRule> index_rule;   ///< of every global index
};

}  // namespace cdpr::studies
