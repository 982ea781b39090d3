#pragma once
// The equilibrium of one three-cable set at a desired pose (MODEL.md §5-6), straight or sagging.

#include "core/math/scalar.hpp"
#include "core/model/set_status.hpp"
#include "core/three_cable/degm_problem.hpp"

namespace cdpr::core {

/// One set's equilibrium, classified.
struct SetResult {
  CableSet set{};
  SetStatus status = SetStatus::kNotConverged;
  int iterations = 0;
  double residual = 0.0;       ///< final max |residual|, m
  Vec3 p = Vec3::Zero();       ///< solved pose, m
  double error = 0.0;          ///< ||p - p_des||, m (eq. 14)
  Vec3 tensions = Vec3::Zero();  ///< N, in set order
  /// The tensions the limits were checked on: `tensions`, or those at p_des with
  /// TensionCheck::kDesiredPose; zero when the set was not solved.
  Vec3 checked_tensions = Vec3::Zero();
  bool feasible() const { return status == SetStatus::kConverged; }
  /// A solved set with a tension <= 0: a cable would push, i.e. go slack, and the platform
  /// would hang from fewer cables (MODEL.md §6). Feasible unless --strict.
  bool pushing() const;
};

}  // namespace cdpr::core
