#pragma once
// The stage cache's field list of the conventions' rows (engine/cache_codec.hpp).

#include <vector>

#include "core/support/field_count.hpp"
#include "engine/cache_codec.hpp"
#include "paper/conventions.hpp"

namespace cdpr::engine {

template <>
struct CacheFields<paper::Convention> {
  template <typename Archive, typename S>
  static void visit(Archive& a, S& s) {
    static_assert(core::field_count<paper::Convention>() == 5, "list every field of Convention");
    a(s.strict, s.tension_check, s.rw_shape, s.winch_z, s.locus);
  }
};

template <>
struct CacheFields<paper::HeadlineNumber> {
  template <typename Archive, typename S>
  static void visit(Archive& a, S& s) {
    static_assert(core::field_count<paper::HeadlineNumber>() == 3, "list every field of HeadlineNumber");
    a(s.name, s.ours, s.paper);
  }
};

template <>
struct CacheFields<paper::ClaimOutcome> {
  template <typename Archive, typename S>
  static void visit(Archive& a, S& s) {
    static_assert(core::field_count<paper::ClaimOutcome>() == 3, "list every field of ClaimOutcome");
    a(s.name, s.holds, s.detail);
  }
};

template <>
struct CacheFields<paper::ConventionRow> {
  template <typename Archive, typename S>
  static void visit(Archive& a, S& s) {
    static_assert(core::field_count<paper::ConventionRow>() == 6, "list every field of ConventionRow");
    a(s.convention, s.numbers, s.smallest_rw_max_test, s.distance, s.claims, s.failure);
  }
};

/// The rows of one model combination: a stage.
template <>
struct CacheFields<std::vector<paper::ConventionRow>> {
  static constexpr const char* kName = "convention_rows";
  static constexpr int kVersion = 1;
  template <typename Archive, typename S>
  static void visit(Archive& a, S& s) {
    a(s);
  }
};

}  // namespace cdpr::engine
