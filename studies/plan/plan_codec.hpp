#pragma once
// The stage cache's field list of a plan run's responses (engine/cache_codec.hpp).

#include "studies/evaluation/evaluation_codec.hpp"
#include "studies/plan/plan_run.hpp"

namespace cdpr::engine {

template <>
struct CacheFields<studies::PlanRunValues> {
  static constexpr const char* kName = "plan_run_values";
  static constexpr int kVersion = 1;
  template <typename Archive, typename S>
  static void visit(Archive& a, S& s) {
    static_assert(core::field_count<studies::PlanRunValues>() == 4, "list every field of PlanRunValues");
    a(s.values, s.errors, s.index_solves, s.rw_max);
  }
};

template <>
struct CacheFields<studies::PlanBatchValues> {
  static constexpr const char* kName = "plan_batch_values";
  static constexpr int kVersion = 1;
  template <typename Archive, typename S>
  static void visit(Archive& a, S& s) {
    static_assert(core::field_count<studies::PlanBatchValues>() == 1, "list every field of PlanBatchValues");
    a(s.runs);
  }
};

}  // namespace cdpr::engine
