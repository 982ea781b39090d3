#pragma once
// One desired pose of a rigid platform with every cable's tension and the solved orientation:
// a fixed-size record for the engine (Python's cdpr.evaluate; the studies keep PointRecord).

#include <array>
#include <vector>

#include "engine/engine_options.hpp"
#include "studies/evaluation/every_cable_record.hpp"
#include "studies/evaluation/warm_chain.hpp"

namespace cdpr::studies {

struct RigidRecord {
  EveryCableRecord cables;       ///< the pose (with its orientation error) and every tension
  std::array<double, 9> R{};   ///< the solved orientation, row-major
};
static_assert(sizeof(RigidRecord) == sizeof(EveryCableRecord) + 9 * sizeof(double));

/// Every pose of a rigid platform through the engine, at its own desired orientation
/// (orientations: (roll, pitch, yaw) in rad, one per point, or empty for the model options').
/// With engine.warm_starts, a point starts from the one before it within `neighbour` m
/// (studies/evaluation/warm_chain.hpp).
/// @throws std::invalid_argument for a point-mass robot, orientations of another count or
///         with |pitch| >= 90 degrees, or more than kMaxRecordCables cables.
std::vector<RigidRecord> evaluate_rigid(const core::Robot& robot, const std::vector<core::Vec3>& points,
                                        const std::vector<core::Vec3>& orientations,
                                        const core::EvaluationOptions& options, const engine::EngineOptions& engine,
                                        double neighbour = kWarmNeighbour);

}  // namespace cdpr::studies
