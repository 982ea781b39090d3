#include "studies/workspace/workspace_study.hpp"

#include <fmt/format.h>

#include <cmath>

#include "core/frame.hpp"
#include "core/largest_box.hpp"

namespace cdpr::studies {

core::GridSpec frame_grid(const core::Robot& robot, double spacing) {
  const core::Frame frame(robot);
  return core::grid_over_box(frame.box_min(), frame.box_max(), spacing);
}

void validate(const StudyContext& ctx, const WorkspaceSettings& settings) {
  if (!(settings.spacing > 0.0) || !std::isfinite(settings.spacing)) {
    throw std::invalid_argument(fmt::format("workspace --spacing = {} m must be > 0", settings.spacing));
  }
  const core::Frame frame(ctx.robot);
  const core::Vec3 extent = frame.box_max() - frame.box_min();
  double nodes = 1.0;
  for (int k = 0; k < 3; ++k) nodes *= std::ceil(extent[k] / settings.spacing) + 1;
  ctx.require_memory(fmt::format("workspace grid at {} m spacing", settings.spacing), nodes);
}

Workspace compute_workspace(const StudyContext& ctx, const WorkspaceSettings& settings,
                            const std::string& name) {
  validate(ctx, settings);
  const core::GridSpec grid = frame_grid(ctx.robot, settings.spacing);
  const core::Frame frame(ctx.robot);
  const core::BoxSearch search{settings.shape, frame.centre().head<2>()};
  const std::string key = fmt::format("workspace spacing {} shape {}", settings.spacing, core::to_string(settings.shape));
  return ctx.stage<Workspace>(name, key, [&] {
    Workspace ws;
    ws.grid = grid;
    const std::vector<PointRecord> records = ctx.evaluate(name, grid.nodes());
    std::vector<std::uint8_t> feasible(records.size());
    for (std::size_t i = 0; i < records.size(); ++i) feasible[i] = records[i].feasible();
    if (const auto box = core::largest_box(grid, feasible, search)) ws.rw_max = core::to_axis_box(grid, *box);
    ws.counts = count_statuses(records);
    return ws;
  });
}

}  // namespace cdpr::studies
