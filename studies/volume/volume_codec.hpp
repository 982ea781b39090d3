#pragma once
// The stage cache's field list of a volume's summary (engine/cache_codec.hpp).

#include "studies/evaluation/evaluation_codec.hpp"
#include "studies/volume/volume_study.hpp"

namespace cdpr::engine {

template <>
struct CacheFields<studies::LimitedVolume> {
  template <typename Archive, typename S>
  static void visit(Archive& a, S& s) {
    static_assert(core::field_count<studies::LimitedVolume>() == 4, "list every field of LimitedVolume");
    a(s.limit, s.V_L, s.R_V, s.z_range);
  }
};

template <>
struct CacheFields<studies::VolumeConvergence> {
  template <typename Archive, typename S>
  static void visit(Archive& a, S& s) {
    static_assert(core::field_count<studies::VolumeConvergence>() == 3, "list every field of VolumeConvergence");
    a(s.box_min, s.box_max, s.fractions);
  }
};

template <>
struct CacheFields<studies::AdaptiveCheck> {
  template <typename Archive, typename S>
  static void visit(Archive& a, S& s) {
    static_assert(core::field_count<studies::AdaptiveCheck>() == 7, "list every field of AdaptiveCheck");
    a(s.checked, s.filled, s.checked_weight, s.status_misplaced, s.misplaced, s.max_error_gap, s.max_orientation_gap);
  }
};

template <>
struct CacheFields<studies::VolumeRuleReport> {
  template <typename Archive, typename S>
  static void visit(Archive& a, S& s) {
    static_assert(core::field_count<studies::VolumeRuleReport>() == 3, "list every field of VolumeRuleReport");
    a(s.rule, s.solved, s.check);
  }
};

template <>
struct CacheFields<studies::VolumeSummary> {
  static constexpr const char* kName = "volume_summary";
  static constexpr int kVersion = 3;
  template <typename Archive, typename S>
  static void visit(Archive& a, S& s) {
    static_assert(core::field_count<studies::VolumeSummary>() == 13, "list every field of VolumeSummary");
    a(s.configuration, s.V_T, s.V_T_counted, s.feasible_volume, s.cell, s.cells, s.counts, s.limits,
      s.orientation_limits, s.curve, s.orientation_curve, s.convergence, s.rule);
  }
};

}  // namespace cdpr::engine
