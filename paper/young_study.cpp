#include "paper/young_study.hpp"

#include <fmt/format.h>

#include <limits>
#include <set>

#include "core/model/parameters.hpp"
#include "paper/paper_plan.hpp"
#include "studies/index/global_index.hpp"
#include "studies/path/path_study.hpp"

namespace cdpr::paper {

using studies::StudyContext;

const PulleyYoung& YoungResult::of(core::Joint joint) const {
  for (const PulleyYoung& p : pulleys) {
    if (p.pulley.joint == joint) return p;
  }
  throw std::invalid_argument("young study: no result for joint " + core::to_string(joint));
}

void validate(const StudyContext& ctx, const YoungSettings& settings) {
  if (settings.n_e < 2) throw std::invalid_argument(fmt::format("--n-e = {} must be at least 2", settings.n_e));
  if (!(settings.e_min > 0.0) || !(settings.e_min < settings.e_max) || settings.e_nominal < settings.e_min ||
      settings.e_nominal > settings.e_max) {
    throw std::invalid_argument(fmt::format("E range [{}, {}] Pa must be positive, increasing and contain the nominal {} Pa",
                                            settings.e_min, settings.e_max, settings.e_nominal));
  }
  for (const core::PulleyDesign& pulley : {settings.sr, settings.dr}) paper_cdpr4(ctx.robot, pulley);
  studies::validate(ctx, studies::ExperimentSettings{settings.index, settings.rw_max});
}

namespace {

core::Robot robot_at(const StudyContext& ctx, const core::PulleyDesign& pulley, double E) {
  core::Robot base = ctx.robot;
  core::EvaluationOptions unused;
  core::Parameter("cable.young_modulus", base.cable_count()).apply(E, &base, &unused);  // §5 moves E equally on all four
  return paper_cdpr4(base, pulley);
}

void sweep_index(const StudyContext& ctx, const core::AxisBox& rw_c, const YoungSettings& settings,
                 const sensitivity::Grid1D& e_grid, PulleyYoung* out) {
  const std::string name = core::to_string(out->pulley.joint);
  std::set<std::size_t> ever_excluded;
  auto index_at = [&](double E) {
    const StudyContext run = ctx.with_robot(robot_at(ctx, out->pulley, E));
    const studies::GlobalIndex g =
        studies::global_index(run, rw_c, settings.index, fmt::format("young_{}_E{:.6g}", name, E / 1e9));
    out->per_e.push_back({E, g.index, g.error, g.solves, g.feasible, g.counts.total() - g.feasible, g.counts});
    ever_excluded.insert(g.infeasible.begin(), g.infeasible.end());
    out->excluded_at_worst_e = std::max(out->excluded_at_worst_e, g.infeasible.size());
    return g.index;
  };
  out->sweep = sensitivity::sweep_1d(e_grid, index_at, sensitivity::serial_for());
  out->band = sensitivity::uncertainty_band(out->sweep, settings.e_nominal);
  out->excluded_at_some_e = ever_excluded.size();
}

// Fig. 19: the path at E_min, E_nominal and E_max, and where E_min and E_max cross.
void path_curves(const StudyContext& ctx, const YoungSettings& settings, PulleyYoung* out) {
  const std::string name = core::to_string(out->pulley.joint);
  const std::vector<core::Vec3> path =
      studies::segment_points(settings.path_from, settings.path_to, settings.path_spacing, &out->s);
  for (double E : {settings.e_min, settings.e_nominal, settings.e_max}) {
    const StudyContext run = ctx.with_robot(robot_at(ctx, out->pulley, E));
    const std::vector<studies::PointRecord> records =
        run.evaluate(fmt::format("young_path_{}_E{:.6g}", name, E / 1e9), path);
    Eigen::VectorXd errors(static_cast<Eigen::Index>(records.size()));
    for (std::size_t i = 0; i < records.size(); ++i) {
      errors[static_cast<Eigen::Index>(i)] =
          records[i].feasible() ? records[i].error : std::numeric_limits<double>::quiet_NaN();
    }
    out->curves.push_back(errors);
  }
  out->crossings = sensitivity::find_crossings(out->s, out->curves[0], out->curves[2]);
}

}  // namespace

YoungResult run_young(const StudyContext& ctx, const YoungSettings& settings) {
  validate(ctx, settings);
  const core::AxisBox rw_c = plan_rw_c(ctx, settings.rw_max);
  const auto e_grid = sensitivity::Grid1D::linspace(settings.e_min, settings.e_max, static_cast<std::size_t>(settings.n_e));
  YoungResult result;
  result.rw_c = rw_c;
  result.index = settings.index;
  result.every_cable = studies::every_cable_equilibrium(ctx);
  result.e_values = e_grid.values();
  for (const core::PulleyDesign& pulley : {settings.sr, settings.dr}) {
    PulleyYoung p;
    p.pulley = pulley;
    sweep_index(ctx, rw_c, settings, e_grid, &p);
    path_curves(ctx, settings, &p);
    result.pulleys.push_back(std::move(p));
  }
  return result;
}

}  // namespace cdpr::paper
