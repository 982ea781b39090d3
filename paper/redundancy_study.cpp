#include "paper/redundancy_study.hpp"

#include <fmt/format.h>
#include <fmt/ostream.h>

#include <fmt/os.h>

#include <cmath>

#include "paper/paper_plan.hpp"
#include "paper/paper_values.hpp"
#include "studies/output/gnuplot.hpp"
#include "studies/output/json_output.hpp"
#include "studies/plane/plane_study.hpp"
#include "studies/volume/volume_study.hpp"

namespace cdpr::paper {

namespace {

ModelOutcome measure(const studies::StudyContext& ctx, const RedundancySettings& s, const std::string& tag) {
  ModelOutcome out;
  const studies::PlaneResult plane = studies::compute_plane(ctx.in(ctx.out_dir + "/" + tag), {table().plane_z, s.plane_n});
  out.centre_error = plane.summary.centre_error.value_or(std::nan(""));
  out.max_plane_error = plane.summary.max_error.value_or(std::nan(""));
  double sum = 0.0;
  std::size_t feasible = 0;
  out.taut.assign(static_cast<std::size_t>(ctx.robot.cable_count()) + 1, 0);
  out.plane = plane.summary.grid;
  for (const studies::PointRecord& r : plane.records) {
    out.taut_map.push_back(r.feasible() && r.every_cable() ? r.feasible_candidates : -1);
    if (!r.feasible()) continue;
    sum += r.error;
    ++feasible;
    if (r.every_cable()) ++out.taut[static_cast<std::size_t>(r.feasible_candidates)];
  }
  out.mean_plane_error = feasible ? sum / static_cast<double>(feasible) : std::nan("");
  studies::VolumeSettings volume;
  volume.limits = {0.05, 0.15};
  volume.spacing = s.cell;
  volume.convergence_check = false;
  volume.write_csv = false;
  volume.curve_max = 0.0;
  const studies::VolumeSummary v = studies::compute_volume(ctx.in(ctx.out_dir + "/" + tag), volume).summary;
  out.rv_005 = v.limits[0].R_V;
  out.rv_015 = v.limits[1].R_V;
  out.index = studies::global_index(ctx, full_run_rw_c(), s.index, "index_" + tag).index;
  return out;
}

}  // namespace

void validate(const studies::StudyContext& ctx, const RedundancySettings& s) {
  if (s.plane_n < 2) throw std::invalid_argument(fmt::format("--n = {} must be at least 2", s.plane_n));
  if (!(s.cell > 0.0)) throw std::invalid_argument(fmt::format("--cell = {} m must be > 0", s.cell));
  studies::validate(s.index);
  (void)ctx;
}

RedundancyResult run_redundancy(const studies::StudyContext& ctx, const RedundancySettings& s) {
  validate(ctx, s);
  RedundancyResult result;
  result.rw_c = full_run_rw_c();
  result.plane_z = table().plane_z;
  const std::vector<std::pair<std::string, core::PulleyDesign>> pulleys = {
      {"SR (Table 1)", {core::Joint::kSR, 0.1, 0.0665}},
      {"DR (Table 1)", {core::Joint::kDR, 0.1, 0.0665}},
      {"SR* (Table 3)", table().optimal_pulley(core::Joint::kSR)},
      {"DR* (Table 3)", table().optimal_pulley(core::Joint::kDR)}};
  for (std::size_t k = 0; k < pulleys.size(); ++k) {
    RedundancyCase c{pulleys[k].first, pulleys[k].second, {}, {}};
    studies::StudyContext base = ctx.with_robot(paper_cdpr4(ctx.robot, c.pulley));
    for (core::CableModel model : {core::CableModel::kBest3, core::CableModel::kAll}) {
      studies::StudyContext run = base;
      run.options.model.cables = model;
      const std::string tag = fmt::format("case{}_{}", k + 1, core::to_string(model));
      (model == core::CableModel::kAll ? c.all : c.best3) = measure(run, s, tag);
    }
    if (ctx.log) {
      fmt::print(*ctx.log, "{}: centre {:.1f} / {:.1f} mm, R_V(0.05) {:.3f} / {:.3f}, R_V(0.15) {:.3f} / {:.3f}, "
                           "index {:.2f} / {:.2f} mm (best3 / all)\n",
                 c.label, 1e3 * c.best3.centre_error, 1e3 * c.all.centre_error, c.best3.rv_005, c.all.rv_005,
                 c.best3.rv_015, c.all.rv_015, 1e3 * c.best3.index, 1e3 * c.all.index);
    }
    result.cases.push_back(c);
  }
  return result;
}

namespace {

nlohmann::json outcome_json(const ModelOutcome& o) {
  nlohmann::json j = {{"plane_centre_error", o.centre_error}, {"plane_mean_error", o.mean_plane_error},
                      {"plane_max_error", o.max_plane_error}, {"R_V_0.05", o.rv_005}, {"R_V_0.15", o.rv_015},
                      {"index", o.index}};
  if (!o.taut.empty() && o.taut.size() > 1) j["plane_nodes_by_taut_cables"] = o.taut;
  return j;
}

}  // namespace

nlohmann::json redundancy_summary_json(const RedundancyResult& r) {
  nlohmann::json cases = nlohmann::json::array();
  for (const RedundancyCase& c : r.cases) {
    cases.push_back({{"robot", c.label}, {"joint", core::to_string(c.pulley.joint)}, {"h", c.pulley.lever_arm},
                     {"r_p", c.pulley.radius}, {"best3", outcome_json(c.best3)}, {"all", outcome_json(c.all)}});
  }
  return {{"study", "redundancy"}, {"plane_z", r.plane_z}, {"rw_c", studies::box_json(r.rw_c)}, {"cases", cases},
          {"note", "best3: the paper's model (three cables of smallest error); all: every cable in the elastic "
                   "equilibrium (MODEL.md §8); errors in m"}};
}

void write_redundancy_figures(const std::string& dir, const RedundancyResult& r) {
  for (std::size_t k = 0; k < r.cases.size(); ++k) {
    const ModelOutcome& o = r.cases[k].all;
    const std::string name = fmt::format("taut_{}", k + 1);
    {
      auto out = fmt::output_file(dir + "/" + name + ".dat");
      out.print("# x y taut_cables (NaN: infeasible), rows of constant y\n");
      for (int j = 0; j < o.plane.n[1]; ++j) {
        for (int i = 0; i < o.plane.n[0]; ++i) {
          const core::Vec3 p = o.plane.node(i, j, 0);
          const int t = o.taut_map[o.plane.index(i, j, 0)];
          out.print("{:.6g} {:.6g} {}\n", p.x(), p.y(), t < 0 ? std::string("NaN") : std::to_string(t));
        }
        out.print("\n");
      }
    }
    studies::write_figure(dir, name, fmt::format(R"gp(set title "{}: taut cables at z = {:g} m, every cable in the equilibrium"
set size ratio -1
set xlabel "x (m)"
set ylabel "y (m)"
set palette maxcolors 4
set cbrange [0.5:4.5]
set cbtics 1
set cblabel "taut cables"
set view map
set pm3d map corners2color c1
splot "{}.dat" using 1:2:3 with pm3d notitle
)gp", r.cases[k].label, r.plane_z, name));
  }
}

std::string redundancy_report_markdown(const RedundancyResult& r) {
  std::string md = fmt::format("# Three cables or all four (CDPR4)\n\nPlane z = {:g} m (Fig. 12), R_V by cells, the global "
                               "index over RW_C ({:.2f} m³, grid). Each cell: best3 / all.\n\n",
                               r.plane_z, r.rw_c.volume());
  md += "| robot | centre error (mm) | mean plane error (mm) | R_V(0.05) | R_V(0.15) | index (mm) | plane nodes with 4 / 3 / 2 / 1 taut |\n";
  md += "|---|---|---|---|---|---|---|\n";
  for (const RedundancyCase& c : r.cases) {
    const auto& t = c.all.taut;
    md += fmt::format("| {} | {:.1f} / {:.1f} | {:.1f} / {:.1f} | {:.3f} / {:.3f} | {:.3f} / {:.3f} | {:.2f} / {:.2f} | {} / {} / {} / {} |\n",
                      c.label, 1e3 * c.best3.centre_error, 1e3 * c.all.centre_error, 1e3 * c.best3.mean_plane_error,
                      1e3 * c.all.mean_plane_error, c.best3.rv_005, c.all.rv_005, c.best3.rv_015, c.all.rv_015,
                      1e3 * c.best3.index, 1e3 * c.all.index, t.size() > 4 ? t[4] : 0, t.size() > 3 ? t[3] : 0,
                      t.size() > 2 ? t[2] : 0, t.size() > 1 ? t[1] : 0);
  }
  md += "\n";
  for (std::size_t k = 0; k < r.cases.size(); ++k) md += fmt::format("![taut cables, {0}](taut_{1}.png) ", r.cases[k].label, k + 1);
  return md + "\n";
}

}  // namespace cdpr::paper
