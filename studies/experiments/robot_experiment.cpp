#include "studies/experiments/robot_experiment.hpp"

#include <fmt/format.h>
#include <fmt/ostream.h>

#include <algorithm>
#include <cmath>

#include "doe/lenth.hpp"

namespace cdpr::studies {

core::GridSpec index_grid(const core::AxisBox& box, std::size_t points) {
  if (points < 8) {
    throw std::invalid_argument(fmt::format("--points = {} must be at least 8 (2 per axis)", points));
  }
  const int n = static_cast<int>(std::ceil(std::cbrt(static_cast<double>(points)) - 1e-9));
  core::GridSpec grid;
  grid.origin = box.min;
  grid.n = {n, n, n};
  grid.spacing = (box.max - box.min) / (n - 1);
  return grid;
}

GlobalIndex global_index(const StudyContext& ctx, const std::vector<core::Vec3>& points,
                         const std::string& name, const std::string& points_key) {
  const nlohmann::json result = ctx.stage(name, "global index " + points_key, [&] {
    const std::vector<PointRecord> records = ctx.evaluate(name, points);
    double sum = 0.0;
    std::size_t feasible = 0;
    std::vector<std::size_t> infeasible;
    for (std::size_t i = 0; i < records.size(); ++i) {
      if (records[i].feasible()) {
        sum += records[i].error;
        ++feasible;
      } else {
        infeasible.push_back(i);
      }
    }
    return nlohmann::json{{"index", feasible ? nlohmann::json(sum / static_cast<double>(feasible)) : nlohmann::json()},
                          {"feasible", feasible},
                          {"statuses", status_counts_json(count_statuses(records))},
                          {"infeasible", infeasible}};
  });
  GlobalIndex out;
  out.index = result["index"].is_null() ? std::numeric_limits<double>::quiet_NaN() : result["index"].get<double>();
  out.feasible = result["feasible"];
  out.counts = status_counts_from_json(result["statuses"]);
  out.infeasible = result["infeasible"].get<std::vector<std::size_t>>();
  return out;
}

std::string box_key(const core::AxisBox& box, std::size_t points) {
  return fmt::format("box {:.17g} {:.17g} {:.17g} {:.17g} {:.17g} {:.17g} points {}", box.min.x(), box.min.y(),
                     box.min.z(), box.max.x(), box.max.y(), box.max.z(), points);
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

}  // namespace

void common_workspace(const StudyContext& base, const RobotExperiment& experiment, double rw_spacing,
                      ExperimentResult* result) {
  const std::size_t runs = experiment.plan.run_count();
  result->runs.resize(runs);
  for (std::size_t run = 0; run < runs; ++run) {
    StudyContext ctx = base;
    ctx.robot = experiment.configure(experiment.plan.plan(), run);
    core::validate(ctx.robot);
    const Workspace ws = compute_workspace(ctx, {rw_spacing}, "rw_max_" + file_name(experiment, run));
    if (!ws.rw_max) {
      throw std::invalid_argument(
          fmt::format("{} ({}) has no feasible box", run_name(experiment, run), ctx.configuration()));
    }
    result->runs[run].robot = ctx.robot;
    result->runs[run].rw_max = ws.rw_max;
    result->rw_c = run == 0 ? *ws.rw_max : core::intersect(result->rw_c, *ws.rw_max);
    if (base.log) {
      fmt::print(*base.log, "{} {} h = {:g} mm r_p = {:g} mm: RW_max [{:.2f}, {:.2f}] x [{:.2f}, {:.2f}] x [{:.2f}, {:.2f}] m, {:.2f} m^3\n",
                 run_name(experiment, run), ctx.configuration(), ctx.robot.pulley.lever_arm * 1e3,
                 ctx.robot.pulley.radius * 1e3, ws.rw_max->min.x(), ws.rw_max->max.x(), ws.rw_max->min.y(),
                 ws.rw_max->max.y(), ws.rw_max->min.z(), ws.rw_max->max.z(), ws.rw_max->volume());
    }
  }
  if (!(result->rw_c.volume() > 0.0)) {
    throw std::invalid_argument("the RW_max of the runs do not intersect: RW_C is empty");
  }
}

ExperimentResult run_robot_experiment(const StudyContext& base, const RobotExperiment& experiment,
                                      const ExperimentSettings& settings) {
  ExperimentResult result;
  common_workspace(base, experiment, settings.rw_spacing, &result);
  const core::GridSpec grid = index_grid(result.rw_c, settings.points);
  result.index_grid = grid.n;
  const std::vector<core::Vec3> points = grid.nodes();
  const std::size_t runs = result.runs.size();
  Eigen::VectorXd response(static_cast<Eigen::Index>(runs));
  for (std::size_t run = 0; run < runs; ++run) {
    StudyContext ctx = base;
    ctx.robot = result.runs[run].robot;
    const GlobalIndex g =
        global_index(ctx, points, "index_" + file_name(experiment, run), box_key(result.rw_c, settings.points));
    RunResult& r = result.runs[run];
    r.counts = g.counts;
    r.feasible = g.feasible;
    r.index = g.index;
    response[static_cast<Eigen::Index>(run)] = r.index;
    if (base.log) {
      fmt::print(*base.log, "{} {}: global index {:.2f} mm over {} points ({} excluded)\n",
                 run_name(experiment, run), ctx.configuration(), r.index * 1e3, r.feasible,
                 points.size() - r.feasible);
    }
  }
  if (!response.allFinite()) {
    throw std::invalid_argument("a run has no feasible point in RW_C: its global index is undefined");
  }
  result.effects = doe::yates_effects(experiment.plan, response);
  result.least_squares = doe::least_squares_effects(experiment.plan, response);
  return result;
}

nlohmann::json experiment_json(const RobotExperiment& experiment, const ExperimentResult& result) {
  nlohmann::json out;
  out["rw_c"] = box_json(result.rw_c);
  out["index_grid"] = result.index_grid;
  out["index_points"] = static_cast<std::size_t>(result.index_grid[0]) * result.index_grid[1] * result.index_grid[2];
  out["effect_definition"] = doe::kEffectDefinition;
  out["grand_mean"] = result.effects.grand_mean;
  out["effects"] = nlohmann::json::object();
  double max_gap = 0.0;
  for (std::size_t e = 0; e < result.effects.effects.size(); ++e) {
    out["effects"][result.effects.effects[e].label] = result.effects.effects[e].value;
    max_gap = std::max(max_gap, std::abs(result.effects.effects[e].value - result.least_squares.effects[e].value));
  }
  out["yates_vs_least_squares_max_difference"] = max_gap;
  const doe::LenthResult lenth = doe::lenth_analysis(result.effects.values());
  out["lenth"] = {{"pse", lenth.pse}, {"me", lenth.me}, {"sme", lenth.sme}};
  const doe::FactorialPlan& plan = experiment.plan.plan();
  out["runs"] = nlohmann::json::array();
  for (std::size_t run = 0; run < result.runs.size(); ++run) {
    nlohmann::json levels = nlohmann::json::object();
    for (std::size_t f = 0; f < plan.factor_count(); ++f) {
      const doe::Factor& factor = plan.factors()[f];
      levels[factor.name()] = factor.is_numeric() ? nlohmann::json(plan.value(run, f))
                                                  : nlohmann::json(plan.label(run, f));
    }
    const RunResult& r = result.runs[run];
    out["runs"].push_back({{"standard_order", run + 1},
                           {"levels", levels},
                           {"index", r.index},
                           {"averaged_points", r.feasible},
                           {"statuses", status_counts_json(r.counts)},
                           {"rw_max", box_json(r.rw_max)}});
  }
  return out;
}

}  // namespace cdpr::studies
