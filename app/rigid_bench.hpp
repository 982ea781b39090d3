#pragma once
// `cdpr bench solver` on a rigid platform: one six-equation equilibrium per pose by the same
// solver (Newton on the energy, Levenberg-Marquardt as fallback) with the analytic Jacobian,
// with Jets, and with forward differences (how the open-source WireX library differentiates),
// timed in the same run.

#include <cstddef>
#include <ostream>

#include "core/three_cable/point_evaluation.hpp"

namespace cdpr::app {

struct RigidBenchSettings {
  int points = 2000;         ///< seeded random reference points in the frame
  std::size_t seed = 1;
  double min_seconds = 0.5;  ///< per method, over its five rounds
  bool json = false;
};

int run_rigid_bench(const core::Robot& robot, const core::EvaluationOptions& options, const RigidBenchSettings& settings,
                    std::ostream& out);

}  // namespace cdpr::app
