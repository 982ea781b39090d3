#include "paper/cogiro_output.hpp"

#include <fmt/format.h>
#include <fmt/os.h>
#include <fmt/ostream.h>

#include <cmath>
#include <filesystem>

#include "doe/lenth.hpp"
#include "paper/optimum_output.hpp"
#include "paper/paper_plan.hpp"
#include "studies/experiment/experiment_output.hpp"
#include "studies/index/index_output.hpp"
#include "studies/output/gnuplot.hpp"
#include "studies/output/json_output.hpp"
#include "studies/output/pareto_chart.hpp"
#include "studies/output/view_output.hpp"
#include "studies/plane/plane_output.hpp"
#include "studies/volume/volume_output.hpp"

namespace cdpr::paper {

using studies::number_or_null;

namespace {

nlohmann::json settings_json(const CogiroSettings& s) {
  return {{"index", studies::index_settings_json(s.plan.index, true)},  // a rigid platform
          {"rw_max", {{"spacing", s.plan.rw_max.spacing},
                      {"shape", core::to_string(s.plan.rw_max.shape)},
                      {"search", studies::to_string(s.plan.rw_max.search)}}},
          {"plane", {{"z", number_or_null(s.plane.z.value_or(NAN))}, {"n", s.plane.n}}},
          {"volume", {{"cell", s.volume.spacing}, {"limits", s.volume.limits},
                      {"orientation_limits", s.volume.orientation_limits},
                      {"convergence_check", s.volume.convergence_check}}},
          {"map", {{"n_rp", s.n_rp}, {"n_h", s.n_h}, {"search", s.search}}},
          {"quick", s.quick}};
}

nlohmann::json pulley_json(const core::PulleyDesign& p) {
  return {{"joint", core::to_string(p.joint)}, {"h", p.lever_arm}, {"r_p", p.radius}};
}

// The index over RW_C, its orientation index and their estimated errors.
nlohmann::json index_json(const studies::GlobalIndex& g) {
  nlohmann::json out;
  studies::add_index_json(g, &out);
  out["orientation_index"] = number_or_null(g.orientation_index);
  out["orientation_index_error"] = number_or_null(g.orientation_index_error);
  return out;
}

nlohmann::json configuration_json(const CogiroConfiguration& c) {
  return {{"configuration", c.name},
          {"pulley", pulley_json(c.robot.pulley)},
          {"plane", studies::plane_summary_json(c.plane)},
          {"volume", studies::volume_summary_json(c.volume)},
          {"rw_c_index", index_json(c.index)}};
}

// The generic experiment summary (standard order) and the runs by Table 2's test number.
nlohmann::json plan_json(const CogiroResult& result) {
  nlohmann::json plan = studies::experiment_json(result.experiment, result.plan);
  const doe::FactorialPlan& p = result.experiment.plan.plan();
  nlohmann::json by_test = nlohmann::json::array();
  for (std::size_t run = 0; run < result.plan.runs.size(); ++run) {
    const studies::RunResult& r = result.plan.runs[run];
    nlohmann::json entry = index_json(r.index);
    entry["test"] = paper_test_number(p, run);
    entry["standard_order"] = run + 1;
    entry["pulley"] = pulley_json(r.robot.pulley);
    entry["rw_max"] = studies::box_json(r.rw_max);
    by_test.push_back(entry);
  }
  std::sort(by_test.begin(), by_test.end(), [](const auto& a, const auto& b) { return a["test"] < b["test"]; });
  plan["tests"] = by_test;
  return plan;
}

nlohmann::json line_json(const CogiroLine& l) {
  const auto slope = [](const std::optional<sensitivity::OriginLineFit>& f) {
    return f ? nlohmann::json(f->slope) : nlohmann::json();
  };
  const auto rms = [](const std::optional<sensitivity::OriginLineFit>& f) {
    return f ? nlohmann::json(f->rms_residual) : nlohmann::json();
  };
  return {{"slope_per_r_p", slope(l.per_r_p)}, {"rms_residual_per_r_p", rms(l.per_r_p)},
          {"interior_minima_per_r_p", l.interior_per_r_p}, {"slope_per_h", slope(l.per_h)},
          {"rms_residual_per_h", rms(l.per_h)}, {"interior_minima_per_h", l.interior_per_h},
          {"paper_slope_cdpr4", l.paper_slope}};
}

nlohmann::json joints_json(const CogiroAnswers::Joints& j) {
  return {{"sr", number_or_null(j.sr)}, {"dr", number_or_null(j.dr)}, {"dr_lower", j.dr_lower()}};
}

nlohmann::json ranking_json(const std::vector<doe::EffectEstimate>& ranking) {
  nlohmann::json out = nlohmann::json::array();
  for (const doe::EffectEstimate& e : ranking) out.push_back({{"effect", e.label}, {"value", e.value}});
  return out;
}

nlohmann::json answers_json(const CogiroAnswers& a) {
  nlohmann::json out;
  out["dr_beats_sr"] = {{"paper", "DR pulleys give smaller errors than SR (Fig. 15, Table 3)"},
                        {"position_index_rw_c", joints_json(a.position)},
                        {"orientation_index_rw_c", joints_json(a.orientation)},
                        {"plan_mean_position", joints_json(a.plan_position)},
                        {"plan_mean_orientation", joints_json(a.plan_orientation)},
                        {"best_in_field_position", joints_json(a.optimum)},
                        {"best_node_in_field_orientation", joints_json(a.optimum_orientation)}};
  out["joint_rp_dominates"] = {{"paper", std::string("the largest effect is ") + CogiroAnswers::kPaperDominant},
                               {"position_ranking", ranking_json(a.position_ranking)},
                               {"position_holds", a.joint_rp_dominates(a.position_ranking)},
                               {"orientation_ranking", ranking_json(a.orientation_ranking)},
                               {"orientation_holds", a.joint_rp_dominates(a.orientation_ranking)}};
  nlohmann::json lines = {{"paper", "the minima lie on h = k r_p, one line per joint (Fig. 17, eqs. 17-18)"}};
  for (const CogiroLine& l : a.position_lines) lines["position"][core::to_string(l.joint)] = line_json(l);
  for (const CogiroLine& l : a.orientation_lines) lines["orientation"][core::to_string(l.joint)] = line_json(l);
  out["optimal_lines"] = lines;
  return out;
}

// The optimum study's summary (lines, optima, every evaluation) with the orientation maps'
// lines and best nodes.
nlohmann::json optimum_json(const OptimumResult& optimum) {
  nlohmann::json out = optimum_summary_json(optimum);
  out.erase("study");
  for (const JointOptimum& j : optimum.joints) {
    if (!j.orientation) continue;
    const std::string name = core::to_string(j.joint);
    const JointOptimum::Orientation& o = *j.orientation;
    const auto slope = [](const MinimaLine& m) { return m.line ? nlohmann::json(m.line->slope) : nlohmann::json(); };
    nlohmann::json entry = {{"slope_per_r_p", slope(o.per_r_p)}, {"slope_per_h", slope(o.per_h)}};
    if (o.best) entry["best_node"] = {{"r_p", o.best->r_p}, {"h", o.best->h}, {"orientation_index", o.best->index}};
    out["orientation"][name] = entry;
  }
  return out;
}

}  // namespace

nlohmann::json cogiro_summary_json(const CogiroResult& result, const CogiroSettings& settings, double seconds) {
  nlohmann::json summary = {{"study", "cogiro"}, {"robot", "cogiro"}, {"settings", settings_json(resolved(settings))}};
  for (const CogiroConfiguration& c : result.configurations) {
    summary["configurations"][core::to_string(c.robot.pulley.joint)] = configuration_json(c);
  }
  summary["rw_c"] = studies::box_json(result.plan.rw_c);
  summary["rw_c_definition"] = "the largest box of the RW_max grid whose nodes are feasible for all eight tests "
                               "(it holds the intersection of their RW_max, which need not meet on CoGiRo)";
  summary["plan"] = plan_json(result);
  summary["optimum"] = optimum_json(result.optimum);
  summary["answers"] = answers_json(cogiro_answers(result));
  summary["seconds"] = seconds;
  return summary;
}

namespace {

// The R_V curves of the three configurations in one figure (each volume folder has its data).
void plot_rv_curves(const std::string& dir, const CogiroResult& result, bool orientation) {
  std::string plots;
  for (const CogiroConfiguration& c : result.configurations) {
    const std::string joint = core::to_string(c.robot.pulley.joint);
    plots += fmt::format("{}\"{}/volume/{}\" using {}:2 with lines lw 2 title \"{}\"", plots.empty() ? "" : ", ", joint,
                         orientation ? "rv_orientation_curve.dat" : "rv_curve.dat", "($1*1e3)", c.name);
  }
  const char* what = orientation ? "orientation error" : "position error ||dp||";
  const char* unit = orientation ? "mrad" : "mm";
  studies::write_figure(dir, orientation ? "rv_orientation" : "rv_position",
                        fmt::format(R"gp(set title "CoGiRo: R_V = V_L / V_T of the {0} (SR, DR, no pulleys)"
set xlabel "{0} limit ({1})"
set ylabel "R_V = V_L / V_T (dimensionless)"
set yrange [0:1]
set grid
plot {2}
)gp", what, unit, plots));
}

void write_plan_data(const std::string& dir, const CogiroResult& result) {
  const doe::FactorialPlan& plan = result.experiment.plan.plan();
  std::vector<std::pair<int, std::string>> rows;
  for (std::size_t run = 0; run < result.plan.runs.size(); ++run) {
    const studies::RunResult& r = result.plan.runs[run];
    rows.emplace_back(paper_test_number(plan, run),
                      fmt::format("{:.6g} {:.6g}", r.index.index * 1e3, r.index.orientation_index * 1e3));
  }
  std::sort(rows.begin(), rows.end());
  auto out = fmt::output_file(dir + "/plan_responses.dat");
  out.print("# test index_mm orientation_index_mrad\n");
  for (const auto& [test, values] : rows) out.print("{} {}\n", test, values);
}

void plot_plan(const std::string& dir, const CogiroResult& result) {
  for (const auto& [name, column, what] : {std::tuple{"plan_responses", 2, "position index (mm)"},
                                           std::tuple{"plan_orientation_responses", 3, "orientation index (mrad)"}}) {
    studies::write_figure(dir, name, fmt::format(R"gp(set title "CoGiRo: {0} of the eight tests of the paper's plan over RW_C"
set style fill solid 0.7 border -1
set boxwidth 0.6
set grid ytics
set xlabel "test (Table 2: 1-4 SR, 5-8 DR)"
set ylabel "{0}"
set xrange [0.3:8.7]
set yrange [0:*]
set xtics 1
plot "plan_responses.dat" using 1:{1} with boxes notitle, "" using 1:{1}:(sprintf("%.2f", ${1})) with labels offset 0,1 notitle
)gp", what, column));
  }
  // The Lenth margins of summary.json's "lenth" and "orientation_lenth" (experiment_json).
  const auto pareto = [&](const char* name, const char* what, const char* unit, const doe::EffectTable& effects) {
    studies::write_pareto_chart(dir, {name, fmt::format("CoGiRo: effects on the {}, mean at +1 minus mean at -1", what),
                                      fmt::format("the {} ({})", what, unit), 1e3},
                                effects, doe::lenth_analysis(effects.values()));
  };
  pareto("plan_effects", "position index", "mm", result.plan.effects);
  if (result.plan.orientation_effects) {
    pareto("plan_orientation_effects", "orientation index", "mrad", *result.plan.orientation_effects);
  }
}

// The position and orientation maps of each joint, in optimum/.
void write_maps(const std::string& dir, const CogiroResult& result, const CogiroSettings& settings) {
  std::filesystem::create_directories(dir);
  const OptimumSettings optimum = optimum_settings(resolved(settings));
  for (const JointOptimum& j : result.optimum.joints) {
    const std::string name = core::to_string(j.joint);
    OptimumMap position = position_map(j, "CoGiRo");
    position.figure = "index_map_" + name;
    position.caption = "";
    position.paper_line_title = "paper's line (CDPR4)";
    write_optimum_map(dir, position, optimum);
    if (!j.orientation) continue;
    const JointOptimum::Orientation& o = *j.orientation;
    OptimumMap map = position;
    map.figure = "orientation_map_" + name;
    map.stem = "orientation_" + name;
    map.map = &o.map;
    map.per_r_p = &o.per_r_p;
    map.per_h = &o.per_h;
    map.followed = nullptr;
    map.best_r_p = o.best ? o.best->r_p : NAN;
    map.best_h = o.best ? o.best->h : NAN;
    map.quantity = "orientation index (mrad)";
    map.cblabel = "mean orientation error (mrad)";
    map.value_column = "orientation_index_mrad";
    write_optimum_map(dir, map, optimum);
  }
}

}  // namespace

void write_cogiro(const studies::StudyContext& ctx, const CogiroResult& result, const CogiroSettings& settings,
                  const nlohmann::json& summary) {
  std::filesystem::create_directories(ctx.out_dir);
  studies::write_summary_json(ctx.out_dir, summary);
  plot_rv_curves(ctx.out_dir, result, false);
  plot_rv_curves(ctx.out_dir, result, true);
  write_plan_data(ctx.out_dir, result);
  plot_plan(ctx.out_dir, result);
  write_maps(ctx.out_dir + "/optimum", result, settings);
  write_cogiro_report(ctx.out_dir + "/report.md", result, settings, summary.value("seconds", 0.0));
  // CoGiRo in 3-D beside the report: with SR pulleys at the centre of its plane, that plane's
  // errors and the plan's RW_C.
  studies::write_view(ctx.out_dir + "/view.html", core::EquilibriumModel(result.of(core::Joint::kSR).robot, ctx.options),
                      core::Vec3(0.0, 0.0, settings.plane.z.value_or(2.0)), ctx.out_dir + "/sr/plane/plane.csv", ctx.out_dir);
  if (ctx.log) log_answers(*ctx.log, cogiro_answers(result));
}

}  // namespace cdpr::paper
