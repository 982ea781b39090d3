#include "studies/experiment/robot_experiment.hpp"

#include <fmt/format.h>
#include <fmt/ostream.h>

#include <algorithm>
#include <cmath>

#include "core/robot/frame.hpp"
#include "core/workspace/largest_box.hpp"

namespace cdpr::studies {

void validate(const StudyContext& ctx, const ExperimentSettings& settings) {
  validate(settings.index);
  validate(ctx, settings.rw_max);
  ctx.require_memory("global index (" + describe(settings.index) + ")", index_nodes(settings.index));
}

namespace {

std::string run_name(const RobotExperiment& experiment, std::size_t run) {
  return experiment.run_name ? experiment.run_name(run) : fmt::format("run {}", run + 1);
}

std::string file_name(const RobotExperiment& experiment, std::size_t run) {
  std::string n = run_name(experiment, run);
  std::replace(n.begin(), n.end(), ' ', '_');
  return n;
}

void log_rw_max(std::ostream& log, const std::string& run, const StudyContext& ctx, const core::AxisBox& b) {
  fmt::print(log, "{} {} h = {:g} mm r_p = {:g} mm: RW_max [{:.2f}, {:.2f}] x [{:.2f}, {:.2f}] x [{:.2f}, {:.2f}] m, {:.2f} m^3\n",
             run, ctx.configuration(), ctx.robot.pulley.lever_arm * 1e3, ctx.robot.pulley.radius * 1e3, b.min.x(),
             b.max.x(), b.min.y(), b.max.y(), b.min.z(), b.max.z(), b.volume());
}

}  // namespace

void log_index(std::ostream& log, const std::string& run, const StudyContext& ctx, const GlobalIndex& g) {
  const std::string orientation =
      std::isfinite(g.orientation_index) ? fmt::format(", orientation {:.3f} mrad", g.orientation_index * 1e3) : "";
  fmt::print(log, "{} {}: global index {:.2f} mm (+- {:.3f} mm, {}){}, {} solves, {} nodes excluded\n", run,
             ctx.configuration(), g.index * 1e3, g.error * 1e3, to_string(g.rule), orientation, g.solves,
             g.counts.total() - g.feasible);
}

void common_workspace(const StudyContext& base, const RobotExperiment& experiment, const WorkspaceSettings& rw_max,
                      ExperimentResult* result) {
  const std::size_t runs = experiment.plan.run_count();
  result->runs.resize(runs);
  for (std::size_t run = 0; run < runs; ++run) {
    const StudyContext ctx = base.with_robot(experiment.configure(experiment.plan.plan(), run));
    core::validate(ctx.robot);
    const Workspace ws = compute_workspace(ctx, rw_max, "rw_max_" + file_name(experiment, run));
    if (!ws.rw_max) {
      throw std::invalid_argument(
          fmt::format("{} ({}) has no feasible box", run_name(experiment, run), ctx.configuration()));
    }
    result->runs[run].robot = ctx.robot;
    result->runs[run].rw_max = ws.rw_max;
    result->rw_c = run == 0 ? *ws.rw_max : core::intersect(result->rw_c, *ws.rw_max);
    if (base.log) log_rw_max(*base.log, run_name(experiment, run), ctx, *ws.rw_max);
  }
  if (!(result->rw_c.volume() > 0.0)) {
    throw std::invalid_argument("the RW_max of the runs do not intersect: RW_C is empty");
  }
}

namespace {

// The feasible nodes of one run on `grid`, every node solved.
std::vector<std::uint8_t> feasible_nodes(const StudyContext& ctx, const core::GridSpec& grid, const std::string& name) {
  const std::vector<PointRecord> records = ctx.evaluate(name, grid.nodes());
  std::vector<std::uint8_t> mask(records.size());
  for (std::size_t i = 0; i < records.size(); ++i) mask[i] = records[i].feasible();
  return mask;
}

}  // namespace

void common_feasible_workspace(const StudyContext& base, const RobotExperiment& experiment,
                               const WorkspaceSettings& rw_max, ExperimentResult* result) {
  validate(base, rw_max);
  const core::GridSpec grid = frame_grid(base.robot, rw_max.spacing);
  const core::BoxSearch search{rw_max.shape, core::Frame(base.robot).centre().head<2>()};
  std::vector<std::uint8_t> common(grid.size(), 1);
  result->runs.resize(experiment.plan.run_count());
  for (std::size_t run = 0; run < result->runs.size(); ++run) {
    const StudyContext ctx = base.with_robot(experiment.configure(experiment.plan.plan(), run));
    core::validate(ctx.robot);
    const std::vector<std::uint8_t> mask = feasible_nodes(ctx, grid, "rw_nodes_" + file_name(experiment, run));
    const std::optional<core::GridBox> box = core::largest_box(grid, mask, search);
    if (!box) {
      throw std::invalid_argument(fmt::format("{} ({}) has no feasible box", run_name(experiment, run), ctx.configuration()));
    }
    for (std::size_t i = 0; i < mask.size(); ++i) common[i] = common[i] && mask[i];
    result->runs[run].robot = ctx.robot;
    result->runs[run].rw_max = core::to_axis_box(grid, *box);
    if (base.log) log_rw_max(*base.log, run_name(experiment, run), ctx, *result->runs[run].rw_max);
  }
  const std::optional<core::GridBox> box = core::largest_box(grid, common, search);
  if (!box) throw std::invalid_argument("no node of the grid is feasible for every run: RW_C is empty");
  result->rw_c = core::to_axis_box(grid, *box);
}

void run_indices(const StudyContext& base, const RobotExperiment& experiment, const IndexSettings& index,
                 ExperimentResult* result) {
  result->index_settings = index;
  result->every_cable = every_cable_equilibrium(base);
  const std::size_t runs = result->runs.size();
  Eigen::VectorXd response(static_cast<Eigen::Index>(runs)), orientation(static_cast<Eigen::Index>(runs));
  for (std::size_t run = 0; run < runs; ++run) {
    RunResult& r = result->runs[run];
    const StudyContext ctx = base.with_robot(r.robot);
    r.index = global_index(ctx, result->rw_c, index, "index_" + file_name(experiment, run));
    response[static_cast<Eigen::Index>(run)] = r.index.index;
    orientation[static_cast<Eigen::Index>(run)] = r.index.orientation_index;
    if (base.log) log_index(*base.log, run_name(experiment, run), ctx, r.index);
  }
  if (!response.allFinite()) {
    throw std::invalid_argument("a run has no feasible point in RW_C: its global index is undefined");
  }
  result->effects = doe::yates_effects(experiment.plan, response);
  result->least_squares = doe::least_squares_effects(experiment.plan, response);
  if (orientation.allFinite()) {  // every run a rigid platform
    result->orientation_effects = doe::yates_effects(experiment.plan, orientation);
    result->orientation_least_squares = doe::least_squares_effects(experiment.plan, orientation);
  }
}

ExperimentResult run_robot_experiment(const StudyContext& base, const RobotExperiment& experiment,
                                      const ExperimentSettings& settings) {
  validate(base, settings);
  ExperimentResult result;
  common_workspace(base, experiment, settings.rw_max, &result);
  run_indices(base, experiment, settings.index, &result);
  return result;
}

}  // namespace cdpr::studies
