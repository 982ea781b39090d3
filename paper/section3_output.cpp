#include "paper/section3_output.hpp"

#include <fmt/format.h>
#include <fmt/os.h>

#include <cmath>
#include <filesystem>

#include "paper/claims_output.hpp"
#include "paper/section3_studies.hpp"
#include "studies/output/gnuplot.hpp"
#include "studies/output/json_output.hpp"

namespace cdpr::paper {

nlohmann::json section3_summary_json(const Section3Result& result, const std::vector<TestedClaim>& claims) {
  nlohmann::json summary = {{"study", "section3"}, {"configurations", nlohmann::json::object()}};
  for (const Section3Configuration& c : result.configurations) {
    summary["configurations"][c.name] = {{"path", path_json(c.robot, c.path)},
                                         {"plane", plane_json(c.robot, c.plane)},
                                         {"volume", volume_json(c.robot, c.volume)}};
  }
  for (const PlaneComparison& p : result.plane_comparisons) {
    summary["plane_comparison"][p.preset] = {{"nodes_feasible_in_both", p.both_feasible},
                                             {"nodes_dr_above_sr", p.dr_above},
                                             {"farthest_dr_above_sr_from_origin", p.farthest_dr_above}};
  }
  summary["checks"] = checks_json(claims);
  return summary;
}

namespace {

void write_path_extremes(const std::string& path, const Section3Result& result) {
  auto out = fmt::output_file(path);
  out.print("# configuration min_error_mm max_error_mm\n");
  for (const Section3Configuration& c : result.configurations) {
    out.print("{} {:.6g} {:.6g}\n", c.name, c.path.min_error.value_or(NAN) * 1e3, c.path.max_error.value_or(NAN) * 1e3);
  }
}

void plot_section3(const std::string& dir, const Section3Result& result) {
  std::string path_plots, rv_plots;
  for (const Section3Configuration& c : result.configurations) {
    path_plots += fmt::format("{}\"{}/path/path.csv\" using 1:(stringcolumn(13) eq \"converged\" ? $8*1000 : NaN) with lines lw 2 title \"{}\"",
                              path_plots.empty() ? "" : ", \\\n     ", c.name, c.name);
    rv_plots += fmt::format("{}\"{}/volume/rv_curve.dat\" using 1:2 with lines lw 2 title \"{}\"",
                            rv_plots.empty() ? "" : ", \\\n     ", c.name, c.name);
  }
  studies::write_figure(dir, "fig10_path_errors", fmt::format(R"gp(set title "Position error along the paths (Fig. 10)"
set xlabel "s along the path (m)"
set ylabel "||dp|| (mm)"
set grid
set datafile separator ","
plot {}
)gp", path_plots));
  studies::write_figure(dir, "fig11_path_min_max", R"gp(set title "Minimum and maximum of ||dp|| along the paths (Fig. 11)"
set style data histogram
set style histogram cluster gap 1
set style fill solid 0.8 border -1
set xlabel "configuration"
set ylabel "||dp|| (mm)"
set grid ytics
plot "path_min_max.dat" using 2:xtic(1) title "min", "" using 3 title "max"
)gp");
  studies::write_figure(dir, "fig14_rv_curves", fmt::format(R"gp(set title "R_V as a function of the error limit (Fig. 14)"
set xlabel "||dp|| limit (m)"
set ylabel "R_V = V_L / V_T (dimensionless)"
set yrange [0:1]
set grid
plot {}
)gp", rv_plots));
}

}  // namespace

void write_section3(const studies::StudyContext& ctx, const Section3Result& result, const nlohmann::json& summary,
                    const std::vector<TestedClaim>& claims) {
  std::filesystem::create_directories(ctx.out_dir);
  studies::write_summary_json(ctx.out_dir, summary);
  write_path_extremes(ctx.out_dir + "/path_min_max.dat", result);
  plot_section3(ctx.out_dir, result);
  if (ctx.log) log_claims(*ctx.log, claims);
}

}  // namespace cdpr::paper
