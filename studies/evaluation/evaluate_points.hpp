#pragma once
// Desired poses of a robot through the engine: every point solved on its own from its own
// p_des (as `cdpr point` does) and written to its own slot, so that results never depend
// on the thread count.

#include <cstdint>
#include <vector>

#include "core/three_cable/point_evaluation.hpp"
#include "engine/engine_options.hpp"
#include "studies/evaluation/point_record.hpp"
#include "studies/evaluation/set_record.hpp"

namespace cdpr::studies {

/// Evaluates every point (nodes outside the frame get kOutsideFrame, not evaluated).
/// @throws engine::Interrupted when stopped by a signal; finished chunks are checkpointed.
std::vector<PointRecord> evaluate_points(const core::Robot& robot,
                                         const std::vector<core::Vec3>& points,
                                         const core::EvaluationOptions& options,
                                         const engine::EngineOptions& engine);

/// Solves every (pose, set) pair from its own p_des. @pre every pose is inside the frame.
/// @throws engine::Interrupted when stopped by a signal; finished chunks are checkpointed.
std::vector<SetRecord> evaluate_sets(const core::Robot& robot, const std::vector<SetJob>& jobs,
                                     const core::EvaluationOptions& options, const engine::EngineOptions& engine);

/// Key of a study's inputs: robot, model and solver options, and the points themselves.
std::uint64_t study_key(const core::Robot& robot, const core::EvaluationOptions& options,
                        const std::vector<core::Vec3>& points);

}  // namespace cdpr::studies
