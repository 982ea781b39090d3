#include "studies/workspace_study.hpp"

#include <fmt/format.h>
#include <fmt/ostream.h>

#include <filesystem>

#include "core/frame.hpp"

namespace cdpr::studies {

core::GridSpec frame_grid(const core::Robot& robot, double spacing) {
  const core::Frame frame(robot);
  return core::grid_over_box(frame.box_min(), frame.box_max(), spacing);
}

Workspace compute_workspace(const StudyContext& ctx, const WorkspaceSettings& settings,
                            const std::string& name) {
  Workspace ws;
  ws.grid = frame_grid(ctx.robot, settings.spacing);
  const nlohmann::json result = ctx.stage(name, fmt::format("workspace spacing {}", settings.spacing), [&] {
    const std::vector<PointRecord> records = ctx.evaluate(name, ws.grid.nodes());
    std::vector<std::uint8_t> feasible(records.size());
    for (std::size_t i = 0; i < records.size(); ++i) feasible[i] = records[i].feasible();
    std::optional<core::AxisBox> rw_max;
    if (const auto box = core::largest_box(ws.grid, feasible)) rw_max = core::to_axis_box(ws.grid, *box);
    return nlohmann::json{{"rw_max", box_json(rw_max)},
                          {"statuses", status_counts_json(count_statuses(records))}};
  });
  ws.rw_max = box_from_json(result["rw_max"]);
  ws.counts = status_counts_from_json(result["statuses"]);
  return ws;
}

std::optional<core::AxisBox> box_from_json(const nlohmann::json& json) {
  if (json.is_null()) return std::nullopt;
  core::AxisBox box;
  for (int k = 0; k < 3; ++k) {
    box.min[k] = json["min"][k].get<double>();
    box.max[k] = json["max"][k].get<double>();
  }
  return box;
}

nlohmann::json box_json(const std::optional<core::AxisBox>& box) {
  if (!box) return nullptr;
  return {{"min", {box->min.x(), box->min.y(), box->min.z()}},
          {"max", {box->max.x(), box->max.y(), box->max.z()}},
          {"volume", box->volume()}};
}

nlohmann::json run_workspace_study(const StudyContext& ctx, const WorkspaceSettings& settings) {
  std::filesystem::create_directories(ctx.out_dir);
  const Workspace ws = compute_workspace(ctx, settings);
  const double node_fraction =
      static_cast<double>(ws.counts.feasible()) / static_cast<double>(ws.counts.total());
  nlohmann::json summary = {
      {"study", "workspace"},
      {"configuration", ctx.configuration()},
      {"grid", {{"n", ws.grid.n}, {"spacing", {ws.grid.spacing.x(), ws.grid.spacing.y(), ws.grid.spacing.z()}}}},
      {"statuses", status_counts_json(ws.counts)},
      {"feasible_node_fraction", node_fraction},
      {"rw_max", box_json(ws.rw_max)},
      {"note", "RW_max: the largest box, faces parallel to the frame, whose grid nodes are all feasible"}};
  write_json(ctx.out_dir + "/summary.json", summary);
  if (ctx.log) {
    if (ws.rw_max) {
      fmt::print(*ctx.log, "{} RW_max: [{:.3f}, {:.3f}] x [{:.3f}, {:.3f}] x [{:.3f}, {:.3f}] m, volume {:.3f} m^3 "
                           "({:.1f} % of the grid nodes feasible)\n",
                 ctx.configuration(), ws.rw_max->min.x(), ws.rw_max->max.x(), ws.rw_max->min.y(),
                 ws.rw_max->max.y(), ws.rw_max->min.z(), ws.rw_max->max.z(), ws.rw_max->volume(),
                 100 * node_fraction);
    } else {
      fmt::print(*ctx.log, "{}: no feasible box\n", ctx.configuration());
    }
  }
  return summary;
}

}  // namespace cdpr::studies
