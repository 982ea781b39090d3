#pragma once
// One desired pose under the all-cable model with every cable's tension: a fixed-size record
// for the engine (PointRecord keeps three tensions, those of a set).

#include <array>
#include <cstdint>
#include <vector>

#include "core/every_cable/every_cable_equilibrium.hpp"
#include "engine/engine_options.hpp"
#include "studies/evaluation/point_record.hpp"

namespace cdpr::studies {

/// Most cables an EveryCableRecord holds.
constexpr int kMaxRecordCables = 12;

struct EveryCableRecord {
  PointRecord point;  ///< as evaluate_points() gives it (tensions zero)
  std::array<double, kMaxRecordCables> tensions{};  ///< N, in cable order, 0 for slack (and unused)
};
static_assert(sizeof(EveryCableRecord) == sizeof(PointRecord) + kMaxRecordCables * sizeof(double));

/// Every point through the engine under the all-cable model (options.model.cables is
/// ignored), with every cable's tension; the same points as evaluate_points() gives.
/// @throws std::invalid_argument for a robot of more than kMaxRecordCables cables.
std::vector<EveryCableRecord> evaluate_every_cable_points(const core::Robot& robot, const std::vector<core::Vec3>& points,
                                                const core::EvaluationOptions& options,
                                                const engine::EngineOptions& engine);

}  // namespace cdpr::studies
