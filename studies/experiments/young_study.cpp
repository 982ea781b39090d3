#include "studies/experiments/young_study.hpp"

#include <fmt/format.h>
#include <fmt/os.h>
#include <fmt/ostream.h>

#include <cmath>
#include <filesystem>
#include <set>

#include "sensitivity/crossings.hpp"
#include "sensitivity/sweep.hpp"
#include "sensitivity/uncertainty_band.hpp"
#include "studies/experiments/paper_doe_study.hpp"
#include "studies/output/gnuplot.hpp"
#include "studies/output/paper_comparison.hpp"
#include "studies/section3/path_study.hpp"

namespace cdpr::studies {

namespace {

struct PaperBand {
  double nominal, minus, plus, crossing;
};

PaperBand paper_band(core::Joint joint) {
  // Fig. 18 and §5.2.
  return joint == core::Joint::kSR ? PaperBand{0.05375, 0.00029, 0.0015, 1.55}
                                   : PaperBand{0.02328, 0.0012, 0.0039, 1.23};
}

}  // namespace

nlohmann::json run_young_study(const StudyContext& ctx, const YoungSettings& settings) {
  if (settings.n_e < 2) throw std::invalid_argument(fmt::format("--n-e = {} must be at least 2", settings.n_e));
  if (!(settings.e_min > 0.0) || !(settings.e_min < settings.e_max) || settings.e_nominal < settings.e_min ||
      settings.e_nominal > settings.e_max) {
    throw std::invalid_argument(fmt::format("E range [{}, {}] Pa must be positive, increasing and contain the nominal {} Pa",
                                            settings.e_min, settings.e_max, settings.e_nominal));
  }
  std::filesystem::create_directories(ctx.out_dir);
  const PlanIndexPoints domain = plan_index_points(ctx, settings.rw_spacing, settings.points);
  const std::vector<core::Vec3>& points = domain.points;
  const std::string& points_key = domain.key;
  const auto e_grid = sensitivity::Grid1D::linspace(settings.e_min, settings.e_max, static_cast<std::size_t>(settings.n_e));
  std::vector<double> s;
  const std::vector<core::Vec3> path = segment_points(settings.path_from, settings.path_to, settings.path_spacing, &s);

  nlohmann::json summary = {{"study", "young"}, {"rw_c", box_json(domain.rw_c)}, {"index_points", points.size()},
                            {"E", e_grid.values()}};
  std::string fig18_plots;
  for (const core::PulleyDesign& pulley : {settings.sr, settings.dr}) {
    const std::string name = core::to_string(pulley.joint);
    auto robot_at = [&](double E) {
      core::Robot base = ctx.robot;
      base.cable.young_modulus = E;
      return paper_cdpr4(base, pulley);
    };
    nlohmann::json per_e = nlohmann::json::array();
    std::set<std::size_t> ever_excluded;
    std::size_t most_excluded = 0;
    auto index_at = [&](double E) {
      StudyContext run = ctx;
      run.robot = robot_at(E);
      const GlobalIndex g = global_index(run, points, fmt::format("young_{}_E{:.6g}", name, E / 1e9), points_key);
      per_e.push_back({{"E", E}, {"index", g.index}, {"averaged_points", g.feasible},
                       {"excluded", points.size() - g.feasible}, {"statuses", status_counts_json(g.counts)}});
      ever_excluded.insert(g.infeasible.begin(), g.infeasible.end());
      most_excluded = std::max(most_excluded, g.infeasible.size());
      return g.index;
    };
    const sensitivity::Sweep1D sweep = sensitivity::sweep_1d(e_grid, index_at, sensitivity::serial_for());
    const sensitivity::UncertaintyBand band = sensitivity::uncertainty_band(sweep, settings.e_nominal);

    // Fig. 19: the path at E_min, E_mean (nominal) and E_max, and where E_min and E_max cross.
    std::vector<Eigen::VectorXd> curves;
    for (double E : {settings.e_min, settings.e_nominal, settings.e_max}) {
      StudyContext run = ctx;
      run.robot = robot_at(E);
      const std::vector<PointRecord> records = run.evaluate(fmt::format("young_path_{}_E{:.6g}", name, E / 1e9), path);
      Eigen::VectorXd errors(static_cast<Eigen::Index>(records.size()));
      for (std::size_t i = 0; i < records.size(); ++i) {
        errors[static_cast<Eigen::Index>(i)] = records[i].feasible() ? records[i].error : std::numeric_limits<double>::quiet_NaN();
      }
      curves.push_back(errors);
    }
    const sensitivity::Crossings crossings = sensitivity::find_crossings(s, curves[0], curves[2]);
    nlohmann::json crossing_list = nlohmann::json::array();
    for (const auto& c : crossings.points) crossing_list.push_back(c.s);
    {
      auto out = fmt::output_file(ctx.out_dir + "/path_" + name + ".dat");
      out.print("# s_m error_mm at E_min, E_nominal, E_max (NaN: infeasible)\n");
      for (std::size_t i = 0; i < s.size(); ++i) {
        const auto k = static_cast<Eigen::Index>(i);
        out.print("{:.6g} {:.9g} {:.9g} {:.9g}\n", s[i], curves[0][k] * 1e3, curves[1][k] * 1e3, curves[2][k] * 1e3);
      }
      auto sweep_out = fmt::output_file(ctx.out_dir + "/index_" + name + ".dat");
      sweep_out.print("# E_GPa index_mm\n");
      for (std::size_t i = 0; i < e_grid.size(); ++i) sweep_out.print("{:.6g} {:.9g}\n", e_grid[i] / 1e9, sweep.values[static_cast<Eigen::Index>(i)] * 1e3);
    }
    const PaperBand paper = paper_band(pulley.joint);
    nlohmann::json entry = {
        {"h", pulley.lever_arm}, {"r_p", pulley.radius},
        {"nominal", band.nominal}, {"minus", band.minus}, {"plus", band.plus},
        {"min", band.min}, {"max", band.max}, {"relative_width", band.relative_width},
        {"crossings", crossing_list},
        {"per_E", per_e},
        {"points_excluded_at_some_E", ever_excluded.size()},
        {"points_excluded_at_worst_E", most_excluded},
        {"note", "each index averages the points feasible at that E; points_excluded_at_some_E counts the points "
                 "of the RW_C grid that are infeasible for at least one E of the sweep"}};
    entry["paper"] = {{"nominal", beside_paper(band.nominal, paper.nominal, "Fig. 18")},
                      {"minus", beside_paper(band.minus, paper.minus, "Fig. 18")},
                      {"plus", beside_paper(band.plus, paper.plus, "Fig. 18")},
                      {"relative_width", beside_paper(band.relative_width, (paper.minus + paper.plus) / paper.nominal,
                                                      "§5.1 (3.33 % SR*, 21.91 % DR*)")}};
    if (!crossings.points.empty()) {
      entry["paper"]["crossing"] = beside_paper(crossings.points.front().s, paper.crossing, "§5.2");
    }
    summary[name] = entry;

    fig18_plots += fmt::format("{}\"index_{}.dat\" using 1:2 with linespoints lw 2 title \"CDPR4_{}*\"",
                               fig18_plots.empty() ? "" : ", \\\n     ", name, name == "sr" ? "SR" : "DR");
    std::string arrows;
    for (const auto& c : crossings.points) {
      arrows += fmt::format("set arrow from {0:g}, graph 0 to {0:g}, graph 1 nohead dashtype 2\n", c.s);
    }
    write_figure(ctx.out_dir, "fig19_" + name, fmt::format(R"gp(set title "CDPR4_{}* error along (-2.32,0,0)->(2.32,0,3.75) for three E (Fig. 19)"
set xlabel "s along the path (m)"
set ylabel "||dp|| (mm)"
set grid
{}plot "path_{}.dat" using 1:2 with lines lw 2 title "E_min = {:g} GPa", \
     "" using 1:3 with lines lw 2 title "E_mean = {:g} GPa", \
     "" using 1:4 with lines lw 2 title "E_max = {:g} GPa"
)gp", name == "sr" ? "SR" : "DR", arrows, name, settings.e_min / 1e9, settings.e_nominal / 1e9, settings.e_max / 1e9));
    if (ctx.log) {
      fmt::print(*ctx.log, "CDPR4_{}* (h = {:g} mm, r_p = {:g} mm): index {:.2f} (-{:.2f}/+{:.2f}) mm, width {:.2f} % "
                           "(paper {:.2f} (-{:.2f}/+{:.2f}) mm); E_min/E_max cross at {} m (paper {:g} m); "
                           "{} points excluded at some E\n",
                 name, pulley.lever_arm * 1e3, pulley.radius * 1e3, band.nominal * 1e3, band.minus * 1e3,
                 band.plus * 1e3, band.relative_width * 100, paper.nominal * 1e3, paper.minus * 1e3, paper.plus * 1e3,
                 crossing_list.dump(), paper.crossing, ever_excluded.size());
    }
  }
  write_figure(ctx.out_dir, "fig18", fmt::format(R"gp(set title "Global index against the Young's modulus (Fig. 18)"
set xlabel "E (GPa)"
set ylabel "mean ||dp|| in RW_C (mm)"
set grid
set arrow from {:g}, graph 0 to {:g}, graph 1 nohead dashtype 2
plot {}
)gp", settings.e_nominal / 1e9, settings.e_nominal / 1e9, fig18_plots));
  write_json(ctx.out_dir + "/summary.json", summary);
  return summary;
}

}  // namespace cdpr::studies
