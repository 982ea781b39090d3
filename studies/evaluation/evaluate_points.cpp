#include "studies/evaluation/evaluate_points.hpp"

#include "core/every_cable/every_cable_equilibrium.hpp"
#include "core/robot/frame.hpp"
#include "core/model/model_serialisation.hpp"
#include "engine/chunked_evaluation.hpp"
#include "engine/hash.hpp"
#include "studies/evaluation/warm_chain.hpp"

#include <cstring>

namespace cdpr::studies {

std::uint64_t study_key(const core::Robot& robot, const core::EvaluationOptions& options,
                        const std::vector<core::Vec3>& points) {
  const std::string model = core::canonical_model(robot, options);
  const std::uint64_t h = engine::fnv1a(model.data(), model.size());
  return engine::fnv1a(points.data(), points.size() * sizeof(core::Vec3), h);
}

std::vector<PointRecord> evaluate_points(const core::Robot& robot,
                                         const std::vector<core::Vec3>& points,
                                         const core::EvaluationOptions& options,
                                         const engine::EngineOptions& engine) {
  const core::Frame frame(robot);
  const core::EquilibriumModel model(robot, options);
  // Warm and cold solves differ in their last bits: a checkpoint of one is not resumed by the other.
  // 1: ties within 1e-9 m; 2: rigid platforms warm-start too.
  const char* starts = engine.warm_starts ? "warm starts 2" : "cold starts 2";
  const std::uint64_t key = engine::fnv1a(starts, std::strlen(starts), study_key(robot, options, points));
  return engine::evaluate_chunks<PointRecord>(
      points.size(), key, engine,
      [&](std::size_t begin, std::size_t end, PointRecord* out) {
        WarmChain chain(engine, begin);
        for (std::size_t i = begin; i < end; ++i, ++out) {
          if (!frame.contains(points[i])) {
            *out = outside_frame_record(points[i]);
            chain.broken();
            continue;
          }
          core::Command command{points[i]};
          chain.prepare(points, i, &command);
          model.solve(command, chain.solving());
          *out = make_record(*chain.solving());
          chain.solved();
        }
      });
}

std::vector<SetRecord> evaluate_sets(const core::Robot& robot, const std::vector<SetJob>& jobs,
                                     const core::EvaluationOptions& options, const engine::EngineOptions& engine) {
  std::vector<core::Vec3> points(jobs.size());
  std::vector<std::int32_t> sets(3 * jobs.size());
  for (std::size_t i = 0; i < jobs.size(); ++i) {
    points[i] = jobs[i].p_des;
    for (int k = 0; k < 3; ++k) sets[3 * i + k] = jobs[i].set[k];
  }
  const std::uint64_t key = engine::fnv1a(sets.data(), sets.size() * sizeof(std::int32_t),
                                          study_key(robot, options, points));
  return engine::evaluate_chunks<SetRecord>(
      jobs.size(), key, engine, [&](std::size_t begin, std::size_t end, SetRecord* out) {
        for (std::size_t i = begin; i < end; ++i, ++out) {
          *out = make_set_record(core::evaluate_set(robot, jobs[i].set, jobs[i].p_des, jobs[i].p_des, options));
        }
      });
}

}  // namespace cdpr::studies
