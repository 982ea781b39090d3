#include "studies/evaluation/every_cable_record.hpp"

#include <fmt/format.h>

#include <stdexcept>

#include "core/robot/frame.hpp"
#include "engine/chunked_evaluation.hpp"
#include "engine/hash.hpp"
#include "studies/evaluation/evaluate_points.hpp"

namespace cdpr::studies {

std::vector<EveryCableRecord> evaluate_every_cable_points(const core::Robot& robot, const std::vector<core::Vec3>& points,
                                                const core::EvaluationOptions& options,
                                                const engine::EngineOptions& engine) {
  if (robot.cable_count() > kMaxRecordCables) {
    throw std::invalid_argument(fmt::format("the all-cable records hold at most {} cables; the robot has {}",
                                            kMaxRecordCables, robot.cable_count()));
  }
  core::EvaluationOptions all = options;
  all.model.cables = core::CableModel::kAll;
  const core::Frame frame(robot);
  const core::EquilibriumModel model(robot, all);
  const std::uint64_t key = study_key(robot, all, points) ^ 0xa11ca61eULL;  // not a PointRecord checkpoint
  return engine::evaluate_chunks<EveryCableRecord>(
      points.size(), key, engine, [&](std::size_t begin, std::size_t end, EveryCableRecord* out) {
        for (std::size_t i = begin; i < end; ++i, ++out) {
          *out = EveryCableRecord{};
          if (!frame.contains(points[i])) {
            out->point = outside_frame_record(points[i]);
            continue;
          }
          const core::Equilibrium e = model.solve(core::Command{points[i]});
          out->point = make_record(e);
          for (std::size_t k = 0; k < e.tensions.size(); ++k) out->tensions[k] = e.tensions[k];
        }
      });
}

}  // namespace cdpr::studies
