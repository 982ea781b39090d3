#include "studies/evaluation/rigid_record.hpp"

#include <fmt/format.h>

#include <stdexcept>

#include "core/robot/frame.hpp"
#include "engine/chunked_evaluation.hpp"
#include "engine/hash.hpp"
#include "studies/evaluation/evaluate_points.hpp"
#include "studies/evaluation/warm_chain.hpp"

namespace cdpr::studies {

namespace {

void check_inputs(const core::Robot& robot, const std::vector<core::Vec3>& points,
                  const std::vector<core::Vec3>& orientations) {
  if (!robot.rigid_platform()) {
    throw std::invalid_argument(fmt::format("robot \"{}\" is a point mass: give its platform's anchors", robot.name));
  }
  if (robot.cable_count() > kMaxRecordCables) {
    throw std::invalid_argument(fmt::format("the records hold at most {} cables; the robot has {}", kMaxRecordCables,
                                            robot.cable_count()));
  }
  if (!orientations.empty() && orientations.size() != points.size()) {
    throw std::invalid_argument(fmt::format("{} orientations for {} points: give one per point", orientations.size(),
                                            points.size()));
  }
  for (std::size_t i = 0; i < orientations.size(); ++i) core::require_valid_rpy(orientations[i], fmt::format("orientations[{}]", i));
}

RigidRecord record_of(const core::Equilibrium& r) {
  RigidRecord out;
  out.cables.point = make_record(r);
  for (std::size_t k = 0; k < r.tensions.size(); ++k) out.cables.tensions[k] = r.tensions[k];
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < 3; ++j) out.R[static_cast<std::size_t>(3 * i + j)] = r.R(i, j);
  }
  return out;
}

}  // namespace

std::vector<RigidRecord> evaluate_rigid(const core::Robot& robot, const std::vector<core::Vec3>& points,
                                        const std::vector<core::Vec3>& orientations,
                                        const core::EvaluationOptions& options, const engine::EngineOptions& engine,
                                        double neighbour) {
  check_inputs(robot, points, orientations);
  const core::Frame frame(robot);
  const core::EquilibriumModel model(robot, options);
  // Not a PointRecord checkpoint; warm and cold solves differ in their last bits, and so do
  // chains of other neighbour distances.
  const std::string starts = engine.warm_starts ? fmt::format("warm starts 1 within {:a} m", neighbour) : "cold starts";
  const std::uint64_t key = engine::fnv1a(
      starts.data(), starts.size(),
      engine::fnv1a(orientations.data(), orientations.size() * sizeof(core::Vec3),
                    study_key(robot, options, points) ^ 0x51dedULL));
  return engine::evaluate_chunks<RigidRecord>(points.size(), key, engine, [&](std::size_t begin, std::size_t end, RigidRecord* out) {
    WarmChain chain(engine, begin, neighbour);
    for (std::size_t i = begin; i < end; ++i, ++out) {
      if (!frame.contains(points[i])) {
        *out = RigidRecord{};
        out->cables.point = outside_frame_record(points[i]);
        chain.broken();
        continue;
      }
      const core::Vec3 rpy = orientations.empty() ? options.model.orientation : orientations[i];
      core::Command command{points[i], core::rotation_from_rpy(rpy)};
      chain.prepare(points, i, &command);
      model.solve(command, chain.solving());
      *out = record_of(*chain.solving());
      chain.solved();
    }
  });
}

}  // namespace cdpr::studies
