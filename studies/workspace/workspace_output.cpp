#include "studies/workspace/workspace_output.hpp"

#include <fmt/format.h>
#include <fmt/ostream.h>

#include <filesystem>

#include "studies/output/json_output.hpp"

namespace cdpr::studies {

namespace {

double node_fraction(const Workspace& ws) {
  return static_cast<double>(ws.feasible_nodes) / static_cast<double>(ws.grid.size());
}

}  // namespace

nlohmann::json workspace_summary_json(const std::string& configuration, const Workspace& ws) {
  return {{"study", "workspace"},
          {"configuration", configuration},
          {"grid", {{"n", ws.grid.n}, {"spacing", vec3_json(ws.grid.spacing)}}},
          {"search", to_string(ws.search)},
          {"solves", ws.solves},
          {"statuses", status_counts_json(ws.counts)},
          {"feasible_node_fraction", node_fraction(ws)},
          {"rw_max", box_json(ws.rw_max)},
          {"note", "RW_max: the largest box, faces parallel to the frame, whose grid nodes are all feasible; search "
                   "columns: each column's feasible nodes found as one run from its neighbours' (statuses: the "
                   "probed nodes), exhaustive: every node"}};
}

void write_workspace(const StudyContext& ctx, const Workspace& ws, const nlohmann::json& summary) {
  std::filesystem::create_directories(ctx.out_dir);
  write_summary_json(ctx.out_dir, summary);
  if (!ctx.log) return;
  if (ws.rw_max) {
    const core::AxisBox& b = *ws.rw_max;
    fmt::print(*ctx.log, "{} RW_max: [{:.3f}, {:.3f}] x [{:.3f}, {:.3f}] x [{:.3f}, {:.3f}] m, volume {:.3f} m^3 "
                         "({:.1f} % of the grid nodes feasible; {} search, {} solves)\n",
               ctx.configuration(), b.min.x(), b.max.x(), b.min.y(), b.max.y(), b.min.z(), b.max.z(), b.volume(),
               100 * node_fraction(ws), to_string(ws.search), ws.solves);
  } else {
    fmt::print(*ctx.log, "{}: no feasible box\n", ctx.configuration());
  }
}

}  // namespace cdpr::studies
