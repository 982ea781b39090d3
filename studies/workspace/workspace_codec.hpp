#pragma once
// The stage cache's field list of a workspace (engine/cache_codec.hpp).

#include "studies/evaluation/evaluation_codec.hpp"
#include "studies/workspace/workspace_study.hpp"

namespace cdpr::engine {

template <>
struct CacheFields<studies::Workspace> {
  static constexpr const char* kName = "workspace";
  static constexpr int kVersion = 1;
  template <typename Archive, typename S>
  static void visit(Archive& a, S& s) {
    static_assert(core::field_count<studies::Workspace>() == 6, "list every field of Workspace");
    a(s.grid, s.search, s.counts, s.solves, s.feasible_nodes, s.rw_max);
  }
};

}  // namespace cdpr::engine
