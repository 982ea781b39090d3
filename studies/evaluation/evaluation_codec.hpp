#pragma once
// The stage cache's field lists (engine/cache_codec.hpp) of the pieces the studies' results
// share: grids, boxes, status counts, orientation errors.

#include "core/support/field_count.hpp"
#include "core/workspace/workspace.hpp"
#include "engine/cache_codec.hpp"
#include "studies/evaluation/orientation_errors.hpp"
#include "studies/evaluation/status_counts.hpp"

namespace cdpr::engine {

template <>
struct CacheFields<core::GridSpec> {
  template <typename Archive, typename S>
  static void visit(Archive& a, S& s) {
    static_assert(core::field_count<core::GridSpec>() == 3, "list every field of GridSpec");
    a(s.origin, s.spacing, s.n);
  }
};

template <>
struct CacheFields<core::AxisBox> {
  template <typename Archive, typename S>
  static void visit(Archive& a, S& s) {
    static_assert(core::field_count<core::AxisBox>() == 2, "list every field of AxisBox");
    a(s.min, s.max);
  }
};

template <>
struct CacheFields<studies::StatusCounts> {
  template <typename Archive, typename S>
  static void visit(Archive& a, S& s) {
    static_assert(core::field_count<studies::StatusCounts>() == 2, "list every field of StatusCounts");
    a(s.by_status, s.pushing);
  }
};

template <>
struct CacheFields<studies::OrientationErrors> {
  template <typename Archive, typename S>
  static void visit(Archive& a, S& s) {
    static_assert(core::field_count<studies::OrientationErrors>() == 3, "list every field of OrientationErrors");
    a(s.min, s.max, s.mean);
  }
};

}  // namespace cdpr::engine
