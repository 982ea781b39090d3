#include "studies/workspace/workspace_study.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

#include "core/workspace/column_search.hpp"
#include "core/robot/frame.hpp"
#include "core/workspace/largest_box.hpp"
#include "studies/evaluation/evaluate_points.hpp"
#include "studies/workspace/workspace_codec.hpp"

namespace cdpr::studies {

namespace {

// The feasible nodes of a grid and what finding them cost.
struct FeasibleNodes {
  std::vector<std::uint8_t> mask;
  std::vector<PointRecord> evaluated;
};

FeasibleNodes every_node(const StudyContext& ctx, const core::GridSpec& grid, const std::string& name) {
  FeasibleNodes out;
  out.evaluated = ctx.evaluate(name, grid.nodes());
  out.mask.resize(out.evaluated.size());
  for (std::size_t i = 0; i < out.evaluated.size(); ++i) out.mask[i] = out.evaluated[i].feasible();
  return out;
}

// The column search, its probes evaluated in parallel batches (no checkpoint: a search takes
// seconds, and the stage is cached once done). Nothing when the seed column is empty.
std::optional<FeasibleNodes> column_nodes(const StudyContext& ctx, const core::GridSpec& grid) {
  engine::EngineOptions engine = ctx.engine;
  engine.checkpoint.clear();
  engine.progress = false;
  FeasibleNodes out;
  const core::FeasibilityOracle oracle = [&](const std::vector<std::size_t>& nodes) {
    std::vector<core::Vec3> points;
    points.reserve(nodes.size());
    for (std::size_t n : nodes) points.push_back(grid.node(n));
    const std::vector<PointRecord> records = evaluate_points(ctx.robot, points, ctx.options, engine);
    std::vector<std::uint8_t> feasible(records.size());
    for (std::size_t k = 0; k < records.size(); ++k) feasible[k] = records[k].feasible();
    out.evaluated.insert(out.evaluated.end(), records.begin(), records.end());
    return feasible;
  };
  const core::Frame frame(ctx.robot);
  const core::Vec3 seed = (frame.centre() - grid.origin).cwiseQuotient(grid.spacing);
  const auto index = [&](int k) { return std::clamp(static_cast<int>(std::lround(seed[k])), 0, grid.n[k] - 1); };
  core::ColumnSearchResult search = core::column_search(grid, index(0), index(1), oracle);
  if (!search.seed_found) return std::nullopt;
  out.mask = std::move(search.mask);
  return out;
}

}  // namespace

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
  const std::string key = fmt::format("workspace spacing {} shape {} search {}", settings.spacing,
                                      core::to_string(settings.shape), to_string(settings.search));
  return ctx.stage<Workspace>(name, key, [&] {
    Workspace ws;
    ws.grid = grid;
    std::optional<FeasibleNodes> nodes;
    // The column search's premise (each column's feasible nodes are one run) holds for the
    // three-cable sets of a robot hanging below its pulleys; for every cable it is not proven
    // (docs/six_dof.md, "Limits"), and a fully constrained robot or a tilted pulley axis breaks
    // the picture of a region hanging in columns (MODEL.md §11). There every node is solved.
    if (settings.search == RwSearch::kColumns && !every_cable_equilibrium(ctx) && core::hangs_below_pulleys(ctx.robot)) {
      nodes = column_nodes(ctx, grid);
    }
    ws.search = nodes ? RwSearch::kColumns : RwSearch::kExhaustive;
    if (!nodes) nodes = every_node(ctx, grid, name);
    if (const auto box = core::largest_box(grid, nodes->mask, search)) ws.rw_max = core::to_axis_box(grid, *box);
    ws.counts = count_statuses(nodes->evaluated);
    ws.solves = ws.counts.total() - ws.counts.of(PointStatus::kOutsideFrame);
    ws.feasible_nodes = static_cast<std::size_t>(std::count(nodes->mask.begin(), nodes->mask.end(), 1));
    return ws;
  }, StageReuse::kByKey);  // the key is the model's and the search's: the name adds nothing
}

StudyOption rw_search_option(RwSearch* search) {
  return StudyOption::parsed("--rw-search",
                             "how RW_max finds its feasible nodes: columns (a few probes per column, the same box when "
                             "each column's feasible nodes are one run; every node for a rigid platform or --cables all) "
                             "or exhaustive (every node)",
                             [search](const std::string& text) { *search = parse_rw_search(text); }, to_string(*search));
}

}  // namespace cdpr::studies
