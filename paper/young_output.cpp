#include "paper/young_output.hpp"

#include <fmt/format.h>
#include <fmt/os.h>
#include <fmt/ostream.h>

#include <filesystem>

#include "paper/comparison_output.hpp"
#include "paper/paper_values.hpp"
#include "studies/index/index_output.hpp"
#include "studies/output/gnuplot.hpp"
#include "studies/output/json_output.hpp"

namespace cdpr::paper {

namespace {

nlohmann::json crossings_json(const PulleyYoung& p) {
  nlohmann::json list = nlohmann::json::array();
  for (const auto& c : p.crossings.points) list.push_back(c.s);
  return list;
}

nlohmann::json pulley_json(const PulleyYoung& p) {
  nlohmann::json per_e = nlohmann::json::array();
  for (const IndexAtE& e : p.per_e) {
    per_e.push_back({{"E", e.E}, {"index", e.index}, {"index_error", e.error}, {"index_solves", e.solves},
                     {"averaged_points", e.averaged}, {"excluded", e.excluded},
                     {"statuses", studies::status_counts_json(e.counts)}});
  }
  const sensitivity::UncertaintyBand& band = p.band;
  nlohmann::json entry = {
      {"h", p.pulley.lever_arm}, {"r_p", p.pulley.radius},
      {"nominal", band.nominal}, {"minus", band.minus}, {"plus", band.plus},
      {"min", band.min}, {"max", band.max}, {"relative_width", band.relative_width},
      {"crossings", crossings_json(p)},
      {"per_E", per_e},
      {"points_excluded_at_some_E", p.excluded_at_some_e},
      {"points_excluded_at_worst_E", p.excluded_at_worst_e},
      {"note", "each index averages over what is feasible at that E; points_excluded_at_some_E counts the nodes "
               "of the index (the RW_C grid, or the surrogate's lattice) that are infeasible for at least one E"}};
  const YoungBesidePaper paper = young_beside_paper(p);
  entry["paper"] = {{"nominal", beside_paper(paper.nominal)},
                    {"minus", beside_paper(paper.minus)},
                    {"plus", beside_paper(paper.plus)},
                    {"relative_width", beside_paper(paper.relative_width)}};
  if (paper.crossing) entry["paper"]["crossing"] = beside_paper(*paper.crossing);
  return entry;
}

}  // namespace

nlohmann::json young_summary_json(const YoungResult& result) {
  nlohmann::json summary = {{"study", "young"}, {"rw_c", studies::box_json(result.rw_c)},
                            {"index_settings", studies::index_settings_json(result.index, result.every_cable)},
                            {"index_points", studies::index_points(result.index, result.every_cable)},
                            {"E", result.e_values}};
  for (const PulleyYoung& p : result.pulleys) summary[core::to_string(p.pulley.joint)] = pulley_json(p);
  return summary;
}

namespace {

void write_data(const std::string& dir, const YoungResult& result, const PulleyYoung& p) {
  const std::string name = core::to_string(p.pulley.joint);
  auto out = fmt::output_file(dir + "/path_" + name + ".dat");
  out.print("# s_m error_mm at E_min, E_nominal, E_max (NaN: infeasible)\n");
  for (std::size_t i = 0; i < p.s.size(); ++i) {
    const auto k = static_cast<Eigen::Index>(i);
    out.print("{:.6g} {:.9g} {:.9g} {:.9g}\n", p.s[i], p.curves[0][k] * 1e3, p.curves[1][k] * 1e3, p.curves[2][k] * 1e3);
  }
  auto sweep_out = fmt::output_file(dir + "/index_" + name + ".dat");
  sweep_out.print("# E_GPa index_mm\n");
  for (std::size_t i = 0; i < result.e_values.size(); ++i) {
    sweep_out.print("{:.6g} {:.9g}\n", result.e_values[i] / 1e9, p.sweep.values[static_cast<Eigen::Index>(i)] * 1e3);
  }
}

void plot_path(const std::string& dir, const PulleyYoung& p, const YoungSettings& settings) {
  std::string arrows;
  for (const auto& c : p.crossings.points) {
    arrows += fmt::format("set arrow from {0:g}, graph 0 to {0:g}, graph 1 nohead dashtype 2\n", c.s);
  }
  const std::string name = core::to_string(p.pulley.joint);
  studies::write_figure(dir, "fig19_" + name, fmt::format(R"gp(set title "CDPR4_{}* error along ({:g},{:g},{:g})->({:g},{:g},{:g}) for three E (Fig. 19)"
set xlabel "s along the path (m)"
set ylabel "||dp|| (mm)"
set grid
{}plot "path_{}.dat" using 1:2 with lines lw 2 title "E_min = {:g} GPa", \
     "" using 1:3 with lines lw 2 title "E_mean = {:g} GPa", \
     "" using 1:4 with lines lw 2 title "E_max = {:g} GPa"
)gp", core::display_name(p.pulley.joint), settings.path_from.x(), settings.path_from.y(), settings.path_from.z(),
      settings.path_to.x(), settings.path_to.y(), settings.path_to.z(), arrows, name, settings.e_min / 1e9,
      settings.e_nominal / 1e9, settings.e_max / 1e9));
}

void plot_sweep(const std::string& dir, const YoungResult& result, const YoungSettings& settings) {
  std::string plots;
  for (const PulleyYoung& p : result.pulleys) {
    plots += fmt::format("{}\"index_{}.dat\" using 1:2 with linespoints lw 2 title \"CDPR4_{}*\"",
                         plots.empty() ? "" : ", \\\n     ", core::to_string(p.pulley.joint),
                         core::display_name(p.pulley.joint));
  }
  studies::write_figure(dir, "fig18", fmt::format(R"gp(set title "Global index against the Young's modulus (Fig. 18)"
set xlabel "E (GPa)"
set ylabel "mean ||dp|| in RW_C (mm)"
set grid
set arrow from {:g}, graph 0 to {:g}, graph 1 nohead dashtype 2
plot {}
)gp", settings.e_nominal / 1e9, settings.e_nominal / 1e9, plots));
}

void log_pulley(std::ostream& log, const PulleyYoung& p) {
  const YoungBand paper = *table().young_band(p.pulley.joint);
  const sensitivity::UncertaintyBand& band = p.band;
  fmt::print(log, "CDPR4_{}* (h = {:g} mm, r_p = {:g} mm): index {:.2f} (-{:.2f}/+{:.2f}) mm, width {:.2f} % "
                  "(paper {:.2f} (-{:.2f}/+{:.2f}) mm); E_min/E_max cross at {} m (paper {:g} m); "
                  "{} points excluded at some E\n",
             core::to_string(p.pulley.joint), p.pulley.lever_arm * 1e3, p.pulley.radius * 1e3, band.nominal * 1e3,
             band.minus * 1e3, band.plus * 1e3, band.relative_width * 100, paper.nominal * 1e3, paper.minus * 1e3,
             paper.plus * 1e3, crossings_json(p).dump(), paper.crossing, p.excluded_at_some_e);
}

}  // namespace

void write_young(const studies::StudyContext& ctx, const YoungResult& result, const YoungSettings& settings,
                 const nlohmann::json& summary) {
  std::filesystem::create_directories(ctx.out_dir);
  for (const PulleyYoung& p : result.pulleys) {
    const std::string name = "young " + core::to_string(p.pulley.joint);
    ctx.timed(name + " sweep and path data (files)", [&] { write_data(ctx.out_dir, result, p); });
    ctx.timed(name + " path figure (data and script)", [&] { plot_path(ctx.out_dir, p, settings); });
    if (ctx.log) log_pulley(*ctx.log, p);
  }
  ctx.timed("young sweep figure (data and script)", [&] { plot_sweep(ctx.out_dir, result, settings); });
  ctx.timed("young summary.json (files)", [&] { studies::write_summary_json(ctx.out_dir, summary); });
}

}  // namespace cdpr::paper
