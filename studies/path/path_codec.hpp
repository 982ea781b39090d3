#pragma once
// The stage cache's field list of a path's summary (engine/cache_codec.hpp).

#include "studies/evaluation/evaluation_codec.hpp"
#include "studies/path/path_study.hpp"

namespace cdpr::engine {

template <>
struct CacheFields<studies::PathSummary> {
  static constexpr const char* kName = "path_summary";
  static constexpr int kVersion = 1;
  template <typename Archive, typename S>
  static void visit(Archive& a, S& s) {
    static_assert(core::field_count<studies::PathSummary>() == 15, "list every field of PathSummary");
    a(s.configuration, s.from, s.to, s.path_length, s.spacing, s.points, s.reached_length, s.reached_from,
      s.feasible_runs, s.min_error, s.min_error_at, s.max_error, s.max_error_at, s.orientation, s.counts);
  }
};

}  // namespace cdpr::engine
