#include "studies/experiments/optimum_study.hpp"

#include <fmt/format.h>
#include <fmt/os.h>
#include <fmt/ostream.h>

#include <cmath>
#include <filesystem>

#include "sensitivity/constrained_optimum.hpp"
#include "sensitivity/line_fit.hpp"
#include "sensitivity/minima_locus.hpp"
#include "sensitivity/sweep.hpp"
#include "studies/experiments/paper_doe_study.hpp"
#include "studies/output/gnuplot.hpp"
#include "studies/output/paper_comparison.hpp"

namespace cdpr::studies {

bool in_study_field(double r_p, double h) {
  constexpr double kTolerance = 1e-12;
  return h >= 0.100 - kTolerance && h <= 0.150 + kTolerance && r_p >= 0.035 - kTolerance &&
         r_p <= 0.098 + kTolerance && h >= r_p - kTolerance;
}

namespace {

struct PaperOptimum {
  double slope, h, r_p, index;
};

PaperOptimum paper_optimum(core::Joint joint) {
  // Eq. (17)-(18) and Table 3.
  return joint == core::Joint::kSR ? PaperOptimum{40.0 / 13.0, 0.1077, 0.035, 0.05375}
                                   : PaperOptimum{5.0 / 4.0, 0.100, 0.080, 0.02328};
}

}  // namespace

nlohmann::json run_optimum_study(const StudyContext& ctx, const OptimumSettings& settings) {
  if (settings.n_rp < 3 || settings.n_h < 3) {
    throw std::invalid_argument(fmt::format("optimum map {} x {} must be at least 3 x 3", settings.n_rp, settings.n_h));
  }
  std::filesystem::create_directories(ctx.out_dir);
  const PlanIndexPoints domain = plan_index_points(ctx, settings.rw_spacing, settings.points);
  const std::vector<core::Vec3>& points = domain.points;
  const std::string& points_key = domain.key;

  const auto rp_grid = sensitivity::Grid1D::linspace(settings.rp_min, settings.rp_max, settings.n_rp);
  const auto h_grid = sensitivity::Grid1D::linspace(settings.h_min, settings.h_max, settings.n_h);
  nlohmann::json summary = {{"study", "optimum"},
                            {"rw_c", box_json(domain.rw_c)},
                            {"index_points", points.size()},
                            {"field", "100 <= h <= 150 mm, 35 <= r_p <= 98 mm, h >= r_p"}};
  for (core::Joint joint : {core::Joint::kSR, core::Joint::kDR}) {
    const std::string name = core::to_string(joint);
    std::size_t evaluations = 0;
    nlohmann::json cells = nlohmann::json::array();  // every evaluation, with what it left out
    std::size_t excluded_total = 0;
    auto index = [&](double r_p, double h) {
      StudyContext run = ctx;
      run.robot = paper_cdpr4(ctx.robot, {joint, h, r_p});
      ++evaluations;
      const GlobalIndex g = global_index(run, points, fmt::format("optimum_{}_rp{:.6g}_h{:.6g}", name, r_p * 1e3, h * 1e3),
                                         points_key);
      cells.push_back({{"r_p", r_p}, {"h", h}, {"index", std::isfinite(g.index) ? nlohmann::json(g.index) : nlohmann::json()},
                       {"excluded", points.size() - g.feasible}, {"statuses", status_counts_json(g.counts)}});
      excluded_total += points.size() - g.feasible;
      return g.index;
    };
    // Each cell runs the parallel engine itself: cells go one after the other.
    const sensitivity::Map2D map = sensitivity::sweep_2d(
        rp_grid, h_grid, index, [](double r_p, double h) { return h >= r_p; }, sensitivity::serial_for());
    const sensitivity::MinimaLocus locus = sensitivity::minima_locus(map, sensitivity::MinimizeOver::kY);
    std::vector<double> rp_interior, h_interior;
    for (const auto& point : locus.points) {
      if (!point.on_boundary) rp_interior.push_back(point.x), h_interior.push_back(point.y);
    }
    nlohmann::json line = {{"locus_points", locus.points.size()}, {"interior_points", rp_interior.size()}};
    double slope = std::numeric_limits<double>::quiet_NaN();
    if (rp_interior.size() >= 2) {
      const sensitivity::OriginLineFit fit = sensitivity::fit_line_through_origin(rp_interior, h_interior);
      slope = fit.slope;
      line["slope"] = fit.slope;
      line["rms_residual"] = fit.rms_residual;
    } else {
      line["slope"] = nullptr;
    }
    line["locus"] = nlohmann::json::array();
    for (const auto& point : locus.points) {
      line["locus"].push_back({{"r_p", point.x}, {"h", point.y}, {"index", point.value}, {"on_boundary", point.on_boundary}});
    }
    const PaperOptimum paper = paper_optimum(joint);
    if (std::isfinite(slope)) line["paper"] = beside_paper(slope, paper.slope, joint == core::Joint::kSR ? "eq. (17)" : "eq. (18)");
    summary["lines"][name] = line;

    // The optimum in the field. The paper takes where the fitted line meets the field; the
    // index grows away from the line and with r_p, so the optimum lies on the field's edge:
    // search the line inside the field and the two edges nearest the origin (h = 100 mm,
    // r_p = 35 mm) by golden section, and keep the best of these and of the grid nodes.
    const sensitivity::GridOptimum node = sensitivity::constrained_optimum(map, in_study_field);
    nlohmann::json optimum = nlohmann::json::object();
    double best_rp = NAN, best_h = NAN, best_index = std::numeric_limits<double>::infinity();
    if (node.found) {
      optimum["grid"] = {{"r_p", node.x}, {"h", node.y}, {"index", node.value}};
      best_rp = node.x, best_h = node.y, best_index = node.value;
    }
    std::string best_from = "grid";
    if (settings.refine) {
      sensitivity::LineSearchOptions options;
      options.golden.tolerance = 2e-4;  // m along the search
      auto consider = [&](const std::string& label, const sensitivity::SegmentMinimum& m) {
        if (!m.found) return;
        optimum[label] = {{"r_p", m.x}, {"h", m.y}, {"index", m.value}, {"on_field_boundary", m.on_field_boundary}};
        if (m.value < best_index) best_rp = m.x, best_h = m.y, best_index = m.value, best_from = label;
      };
      if (std::isfinite(slope)) {
        consider("on_line", sensitivity::minimize_on_origin_line(index, slope, 0.030, 0.100, in_study_field, options));
      }
      consider("on_edge_h_100", sensitivity::minimize_on_segment(index, {0.035, 0.100}, {0.098, 0.100}, {}, options));
      consider("on_edge_rp_35", sensitivity::minimize_on_segment(index, {0.035, 0.100}, {0.035, 0.150}, {}, options));
    }
    if (!std::isfinite(best_index)) {
      throw std::invalid_argument(fmt::format("optimum study: no finite global index of CDPR4_{} in the field", name));
    }
    optimum["found_by"] = best_from;
    optimum["r_p"] = best_rp;
    optimum["h"] = best_h;
    optimum["index"] = best_index;
    optimum["paper"] = {{"r_p", beside_paper(best_rp, paper.r_p, "Table 3")},
                        {"h", beside_paper(best_h, paper.h, "Table 3")},
                        {"index", beside_paper(best_index, paper.index, "Table 3")}};
    if (optimum.contains("on_line")) {
      optimum["paper"]["line_in_field_index"] =
          beside_paper(optimum["on_line"]["index"].get<double>(), paper.index, "Table 3 (the paper's method)");
    }
    summary["optima"][name] = optimum;
    summary["evaluations"][name] = evaluations;
    summary["evaluated"][name] = cells;
    summary["excluded_points"][name] = excluded_total;

    // Map data (mm) and figure.
    {
      auto out = fmt::output_file(ctx.out_dir + "/map_" + name + ".dat");
      out.print("# r_p_mm h_mm index_mm (NaN outside h >= r_p)\n");
      for (std::size_t j = 0; j < map.y.size(); ++j) {
        for (std::size_t i = 0; i < map.x.size(); ++i) {
          const double v = map.values(static_cast<Eigen::Index>(i), static_cast<Eigen::Index>(j));
          if (std::isfinite(v)) out.print("{:.6g} {:.6g} {:.6g}\n", map.x[i] * 1e3, map.y[j] * 1e3, v * 1e3);
          else out.print("{:.6g} {:.6g} NaN\n", map.x[i] * 1e3, map.y[j] * 1e3);
        }
        out.print("\n");
      }
      auto lines_out = fmt::output_file(ctx.out_dir + "/lines_" + name + ".dat");
      lines_out.print("# r_p_mm h_fitted_mm h_paper_mm\n");
      for (int k = 0; k <= 100; ++k) {
        const double r = settings.rp_max * 1e3 * k / 100.0;
        lines_out.print("{:.6g} {:.6g} {:.6g}\n", r, std::isfinite(slope) ? r * slope : NAN, r * paper.slope);
      }
      auto locus_out = fmt::output_file(ctx.out_dir + "/locus_" + name + ".dat");
      locus_out.print("# r_p_mm h_mm (interior minima)\n");
      for (std::size_t k = 0; k < rp_interior.size(); ++k) locus_out.print("{:.6g} {:.6g}\n", rp_interior[k] * 1e3, h_interior[k] * 1e3);
    }
    const int first_test = joint == core::Joint::kSR ? 1 : 5;
    std::string labels;
    const double corners[4][2] = {{35, 100}, {98, 100}, {35, 150}, {98, 150}};
    for (int k = 0; k < 4; ++k) {
      labels += fmt::format("set label \"T{}\" at {},{} point pt 7 ps 1 offset 0.5,0.5 front\n", first_test + k,
                            corners[k][0], corners[k][1]);
    }
    write_figure(ctx.out_dir, "fig17_" + name, fmt::format(R"gp(set title "CDPR4_{} global index (mm) over (r_p, h) (Fig. 17): fitted h = {:.3f} r_p, paper {:.3f} r_p"
set xlabel "r_p (mm)"
set ylabel "h (mm)"
set xrange [0:{:g}]
set yrange [0:{:g}]
set view map
set pm3d map
set contour base
set cntrparam levels auto 15
unset clabel
set key top left opaque
set palette rgbformulae 33,13,10
set cblabel "mean ||dp|| (mm)"
set object 1 polygon from 35,100 to 98,100 to 98,150 to 35,150 to 35,100 front fs empty border lc rgb "white" lw 2
{}set label "optimum" at {:g},{:g} point pt 6 ps 2 lc rgb "white" front
splot "map_{}.dat" using 1:2:3 with pm3d notitle, \
      "map_{}.dat" using 1:2:3 with lines nosurface lc rgb "black" notitle, \
      "locus_{}.dat" using 1:2:(0) nocontours with points pt 2 lc rgb "white" title "minima", \
      "lines_{}.dat" using 1:2:(0) nocontours with lines lw 2 lc rgb "white" title "fitted line", \
      "lines_{}.dat" using 1:3:(0) nocontours with lines dashtype 2 lw 2 lc rgb "black" title "paper's line"
)gp",
        name == "sr" ? "SR" : "DR", std::isfinite(slope) ? slope : 0.0, paper.slope, settings.rp_max * 1e3,
        settings.h_max * 1e3, labels, best_rp * 1e3, best_h * 1e3, name, name, name, name, name));
    if (ctx.log) {
      fmt::print(*ctx.log, "CDPR4_{}: fitted h = {} r_p (paper {:.3f}); optimum in the field h = {:.1f} mm, "
                           "r_p = {:.1f} mm, index {:.2f} mm (paper h = {:g}, r_p = {:g}, {:.2f} mm)\n",
                 name, std::isfinite(slope) ? fmt::format("{:.3f}", slope) : "(none: fewer than 2 interior minima)",
                 paper.slope, best_h * 1e3, best_rp * 1e3, best_index * 1e3, paper.h * 1e3,
                 paper.r_p * 1e3, paper.index * 1e3);
    }
  }
  write_json(ctx.out_dir + "/summary.json", summary);
  return summary;
}

}  // namespace cdpr::studies
