#pragma once
// The stage cache's field list of a global index (engine/cache_codec.hpp).

#include "studies/evaluation/evaluation_codec.hpp"
#include "studies/index/global_index.hpp"

namespace cdpr::engine {

template <>
struct CacheFields<studies::GlobalIndex> {
  static constexpr const char* kName = "global_index";
  static constexpr int kVersion = 1;
  template <typename Archive, typename S>
  static void visit(Archive& a, S& s) {
    static_assert(core::field_count<studies::GlobalIndex>() == 11, "list every field of GlobalIndex");
    a(s.rule, s.index, s.orientation_index, s.orientation_index_error, s.error, s.solves, s.set_solves, s.feasible,
      s.feasible_fraction, s.counts, s.infeasible);
  }
};

}  // namespace cdpr::engine
