#pragma once
// `cdpr bench solver --cable-model catenary`: the cost of one desired pose with sagging cables
// against the straight model's on the same seeded random points, timed in the same run, and
// how far the weight moves the platform there.

#include <ostream>

#include "app/rigid_bench.hpp"

namespace cdpr::app {

/// The model of `options` (three-cable sets, --cables all, or a rigid platform) with
/// catenaries and with straight cables.
int run_catenary_bench(const core::Robot& robot, const core::EvaluationOptions& options, const RigidBenchSettings& settings,
                       std::ostream& out);

}  // namespace cdpr::app
