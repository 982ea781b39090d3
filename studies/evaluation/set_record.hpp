#pragma once
// One solved (desired pose, cable set) pair, fixed-size so that it can be checkpointed as
// raw bytes: what the surrogate index interpolates.

#include <array>
#include <cstdint>
#include <type_traits>

#include "core/three_cable/point_evaluation.hpp"

namespace cdpr::studies {

/// A (pose, set) pair to solve.
struct SetJob {
  core::Vec3 p_des = core::Vec3::Zero();
  core::CableSet set{};
};

struct SetRecord {
  core::Vec3 p = core::Vec3::Zero();                 ///< solved pose, m
  core::Vec3 tensions = core::Vec3::Zero();          ///< N, set order
  core::Vec3 checked_tensions = core::Vec3::Zero();  ///< N, those the limits were checked on
  double error = 0.0;                                ///< ||p - p_des||, m
  double residual = 0.0;                             ///< m
  std::array<std::int32_t, 3> set{{-1, -1, -1}};
  std::int32_t status = 0;  ///< core::SetStatus
  std::int32_t iterations = 0;
  std::int32_t padding = 0;  ///< keeps the record free of padding bytes
};
static_assert(std::is_standard_layout_v<SetRecord>);
static_assert(sizeof(SetRecord) == 3 * sizeof(core::Vec3) + 2 * sizeof(double) + 6 * sizeof(std::int32_t),
              "SetRecord must have no padding: checkpoints store its bytes");

SetRecord make_set_record(const core::SetResult& result);
core::SetResult to_set_result(const SetRecord& record);

/// True when the set was solved to a pose with tensions (converged, slack or over tension),
/// feasible or not: the values a surrogate may interpolate.
bool solved(const core::SetResult& result);

}  // namespace cdpr::studies
