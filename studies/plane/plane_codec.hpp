#pragma once
// The stage cache's field list of a plane's summary (engine/cache_codec.hpp).

#include "studies/evaluation/evaluation_codec.hpp"
#include "studies/plane/plane_study.hpp"

namespace cdpr::engine {

template <>
struct CacheFields<studies::PlaneSummary> {
  static constexpr const char* kName = "plane_summary";
  static constexpr int kVersion = 1;
  template <typename Archive, typename S>
  static void visit(Archive& a, S& s) {
    static_assert(core::field_count<studies::PlaneSummary>() == 13, "list every field of PlaneSummary");
    a(s.configuration, s.z, s.grid, s.counts, s.min_error, s.max_error, s.centre_error, s.min_at, s.max_at,
      s.corner_error, s.orientation, s.chosen_sets, s.node_errors);
  }
};

}  // namespace cdpr::engine
