#include "paper/optimum_output.hpp"

#include <fmt/format.h>
#include <fmt/os.h>
#include <fmt/ostream.h>

#include <cmath>
#include <filesystem>

#include "paper/comparison_output.hpp"
#include "paper/paper_plan.hpp"
#include "paper/paper_values.hpp"
#include "studies/index/index_output.hpp"
#include "studies/output/gnuplot.hpp"
#include "studies/output/json_output.hpp"

namespace cdpr::paper {

namespace {

nlohmann::json slope_json(const MinimaLine& m) { return m.line ? nlohmann::json(m.line->slope) : nlohmann::json(); }

nlohmann::json locus_json(const MinimaLine& m) {
  nlohmann::json points = nlohmann::json::array();
  for (const auto& p : m.locus.points) {
    points.push_back({{"r_p", p.x}, {"h", p.y}, {"index", p.value}, {"on_boundary", p.on_boundary}});
  }
  return points;
}

// `slope` is the line the optimum search follows (`locus`); slope_per_r_p and slope_per_h
// the two loci of the same valley, each beside the paper's.
nlohmann::json line_json(const JointOptimum& j) {
  const MinimaLine& m = j.per_r_p;
  nlohmann::json line = {{"locus_points", m.locus.points.size()}, {"interior_points", m.rp_interior.size()}};
  line["slope"] = j.line ? nlohmann::json(j.line->slope) : nlohmann::json();
  line["locus_followed"] = to_string(j.locus);
  line["slope_per_r_p"] = slope_json(m);
  line["slope_per_h"] = slope_json(j.per_h);
  if (j.line) line["rms_residual"] = j.line->rms_residual;
  line["locus"] = locus_json(m);
  line["locus_per_h"] = locus_json(j.per_h);
  const LinesBesidePaper paper = lines_beside_paper(j);
  if (paper.followed) line["paper"] = beside_paper(*paper.followed);
  if (paper.per_r_p) line["paper_per_r_p"] = beside_paper(*paper.per_r_p);
  if (paper.per_h) line["paper_per_h"] = beside_paper(*paper.per_h);
  return line;
}

nlohmann::json optima_json(const JointOptimum& j) {
  nlohmann::json optimum = nlohmann::json::object();
  for (const OptimumCandidate& c : j.candidates) {
    optimum[c.label] = {{"r_p", c.r_p}, {"h", c.h}, {"index", c.index}};
    if (c.on_field_boundary) optimum[c.label]["on_field_boundary"] = *c.on_field_boundary;
  }
  optimum["found_by"] = j.best.label;
  optimum["r_p"] = j.best.r_p;
  optimum["h"] = j.best.h;
  optimum["index"] = j.best.index;
  const OptimumBesidePaper paper = optimum_beside_paper(j);
  optimum["paper"] = {{"r_p", beside_paper(paper.r_p)}, {"h", beside_paper(paper.h)}, {"index", beside_paper(paper.index)}};
  if (paper.line_in_field_index) optimum["paper"]["line_in_field_index"] = beside_paper(*paper.line_in_field_index);
  return optimum;
}

nlohmann::json evaluated_json(const JointOptimum& j) {
  nlohmann::json cells = nlohmann::json::array();
  for (const EvaluatedCell& c : j.evaluated) {
    cells.push_back({{"r_p", c.r_p}, {"h", c.h}, {"index", studies::number_or_null(c.index)},
                     {"index_error", studies::number_or_null(c.error)},
                     {"index_solves", c.solves}, {"excluded", c.excluded},
                     {"statuses", studies::status_counts_json(c.counts)}});
  }
  return cells;
}

}  // namespace

nlohmann::json optimum_summary_json(const OptimumResult& result) {
  const PaperTable& t = table();
  nlohmann::json summary = {{"study", "optimum"},
                            {"rw_c", studies::box_json(result.rw_c)},
                            {"index_settings", studies::index_settings_json(result.index, result.every_cable)},
                            {"index_points", studies::index_points(result.index, result.every_cable)},
                            {"field", fmt::format("{:g} <= h <= {:g} mm, {:g} <= r_p <= {:g} mm, h >= r_p", t.h_low * 1e3,
                                                  t.h_high * 1e3, t.r_p_low * 1e3, t.r_p_high * 1e3)}};
  for (const JointOptimum& j : result.joints) {
    const std::string name = core::to_string(j.joint);
    summary["lines"][name] = line_json(j);
    summary["optima"][name] = optima_json(j);
    summary["evaluations"][name] = j.evaluated.size();
    summary["evaluated"][name] = evaluated_json(j);
    summary["excluded_points"][name] = j.excluded_points;
  }
  return summary;
}

namespace {

// map_<stem>.dat, lines_<stem>.dat, locus_<stem>.dat and locus_per_h_<stem>.dat of one map.
void write_data(const std::string& dir, const OptimumMap& m, const OptimumSettings& settings) {
  const double paper_slope = table().optimum(m.joint)->slope;
  auto out = fmt::output_file(dir + "/map_" + m.stem + ".dat");
  out.print("# r_p_mm h_mm {} (NaN outside h >= r_p)\n", m.value_column);
  for (std::size_t jy = 0; jy < m.map->y.size(); ++jy) {
    for (std::size_t i = 0; i < m.map->x.size(); ++i) {
      const double v = m.map->values(static_cast<Eigen::Index>(i), static_cast<Eigen::Index>(jy));
      if (std::isfinite(v)) out.print("{:.6g} {:.6g} {:.6g}\n", m.map->x[i] * 1e3, m.map->y[jy] * 1e3, v * 1e3);
      else out.print("{:.6g} {:.6g} NaN\n", m.map->x[i] * 1e3, m.map->y[jy] * 1e3);
    }
    out.print("\n");
  }
  auto lines_out = fmt::output_file(dir + "/lines_" + m.stem + ".dat");
  lines_out.print("# r_p_mm h_fitted_per_r_p_mm h_paper_mm h_fitted_per_h_mm\n");
  const auto along = [](const MinimaLine& line, double r) { return line.line ? r * line.line->slope : NAN; };
  for (int k = 0; k <= 100; ++k) {
    const double r = settings.rp_max * 1e3 * k / 100.0;
    lines_out.print("{:.6g} {:.6g} {:.6g} {:.6g}\n", r, along(*m.per_r_p, r), r * paper_slope, along(*m.per_h, r));
  }
  for (const auto& [file, line] : {std::pair{"locus_", m.per_r_p}, std::pair{"locus_per_h_", m.per_h}}) {
    auto locus_out = fmt::output_file(dir + "/" + file + m.stem + ".dat");
    locus_out.print("# r_p_mm h_mm (interior minima)\n");
    for (std::size_t k = 0; k < line->rp_interior.size(); ++k) {
      locus_out.print("{:.6g} {:.6g}\n", line->rp_interior[k] * 1e3, line->h_interior[k] * 1e3);
    }
  }
}

// The plan's tests at the corners of the field: T1-T4 for SR, T5-T8 for DR.
std::string test_labels(core::Joint joint) {
  const PaperTable& t = table();
  const int first_test = first_test_of(joint);
  const double corners[4][2] = {{t.r_p_low, t.h_low}, {t.r_p_high, t.h_low}, {t.r_p_low, t.h_high}, {t.r_p_high, t.h_high}};
  std::string labels;
  for (int k = 0; k < 4; ++k) {
    labels += fmt::format("set label \"T{}\" at {:g},{:g} point pt 7 ps 1 offset 0.5,0.5 front\n", first_test + k,
                          corners[k][0] * 1e3, corners[k][1] * 1e3);
  }
  return labels;
}

void plot_map(const std::string& dir, const OptimumMap& m, const OptimumSettings& settings) {
  const PaperTable& t = table();
  const auto slope = [](const MinimaLine& line) { return line.line ? line.line->slope : 0.0; };
  const std::optional<sensitivity::OriginLineFit>& first = m.followed ? *m.followed : m.per_r_p->line;
  // A map (splot) places an outside key off the canvas: fixed margins, the key below them on
  // a gray ground (its white entries would vanish on white), the title clear of T3 and T4.
  studies::write_figure(dir, m.figure, fmt::format(R"gp(set title "{0}_{1} {14} over (r_p, h){15}: h = {2:.3f} r_p (best h per r_p), {13:.3f} r_p (best r_p per h); paper {3:.3f} r_p"
set xlabel "r_p (mm)"
set ylabel "h (mm)"
set xrange [0:{4:g}]
set yrange [0:{5:g}]
set view map
set pm3d map
set contour base
set cntrparam levels auto 15
unset clabel
set lmargin at screen 0.09
set rmargin at screen 0.84
set bmargin at screen 0.2
set tmargin at screen 0.85
set title offset 0,1.5
set key at screen 0.5, 0.1 center center horizontal maxrows 2 opaque fc rgb "gray60" box
set palette rgbformulae 33,13,10
set cblabel "{16}"
set object 1 polygon from {6:g},{7:g} to {8:g},{7:g} to {8:g},{9:g} to {6:g},{9:g} to {6:g},{7:g} front fs empty border lc rgb "white" lw 2
{10}set label "optimum" at {11:g},{12:g} point pt 6 ps 2 lc rgb "white" front
splot "map_{17}.dat" using 1:2:3 with pm3d notitle, \
      "map_{17}.dat" using 1:2:3 with lines nosurface lc rgb "black" notitle, \
      "locus_{17}.dat" using 1:2:(0) nocontours with points pt 2 lc rgb "white" title "minima: best h for each r_p", \
      "locus_per_h_{17}.dat" using 1:2:(0) nocontours with points pt 1 lc rgb "gray" title "minima: best r_p for each h", \
      "lines_{17}.dat" using 1:2:(0) nocontours with lines lw 2 lc rgb "white" title "fitted line (per r_p)", \
      "lines_{17}.dat" using 1:4:(0) nocontours with lines lw 2 dashtype 3 lc rgb "gray" title "fitted line (per h)", \
      "lines_{17}.dat" using 1:3:(0) nocontours with lines dashtype 2 lw 2 lc rgb "black" title "{18}"
)gp",
        m.robot, core::display_name(m.joint), first ? first->slope : 0.0, table().optimum(m.joint)->slope, settings.rp_max * 1e3,
        settings.h_max * 1e3, t.r_p_low * 1e3, t.h_low * 1e3, t.r_p_high * 1e3, t.h_high * 1e3, test_labels(m.joint),
        m.best_r_p * 1e3, m.best_h * 1e3, slope(*m.per_h), m.quantity, m.caption, m.cblabel, m.stem, m.paper_line_title));
}

}  // namespace

OptimumMap position_map(const JointOptimum& j, const std::string& robot) {
  const std::string name = core::to_string(j.joint);
  return {robot, "fig17_" + name, name, j.joint, &j.map, &j.per_r_p, &j.per_h, &j.line, j.best.r_p, j.best.h};
}

void write_optimum_map(const std::string& dir, const OptimumMap& map, const OptimumSettings& settings) {
  write_data(dir, map, settings);
  plot_map(dir, map, settings);
}

void write_optimum(const studies::StudyContext& ctx, const OptimumResult& result, const OptimumSettings& settings,
                   const nlohmann::json& summary) {
  std::filesystem::create_directories(ctx.out_dir);
  for (const JointOptimum& j : result.joints) {
    const std::string joint = core::to_string(j.joint);
    ctx.timed("optimum " + joint + " map, loci and line (files)", [&] { write_data(ctx.out_dir, position_map(j), settings); });
    ctx.timed("optimum " + joint + " figures (data and scripts)", [&] { plot_map(ctx.out_dir, position_map(j), settings); });
    if (!ctx.log) continue;
    const Optimum paper = *table().optimum(j.joint);
    fmt::print(*ctx.log, "CDPR4_{}: fitted h = {} r_p (paper {:.3f}); optimum in the field h = {:.1f} mm, "
                         "r_p = {:.1f} mm, index {:.2f} mm (paper h = {:g}, r_p = {:g}, {:.2f} mm)\n",
               core::to_string(j.joint), j.line ? fmt::format("{:.3f}", j.line->slope) : "(none: fewer than 2 interior minima)",
               paper.slope, j.best.h * 1e3, j.best.r_p * 1e3, j.best.index * 1e3, paper.h * 1e3, paper.r_p * 1e3,
               paper.index * 1e3);
  }
  ctx.timed("optimum summary.json (files)", [&] { studies::write_summary_json(ctx.out_dir, summary); });
}

}  // namespace cdpr::paper
