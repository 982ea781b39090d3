#include "studies/plan/plan_figures.hpp"

#include <fmt/format.h>
#include <fmt/os.h>

#include <cctype>
#include <map>

#include "core/model/parameters.hpp"
#include "doe/half_normal.hpp"
#include "studies/output/gnuplot.hpp"
#include "studies/output/pareto_chart.hpp"
#include "studies/plan/surface_output.hpp"

namespace cdpr::studies {

std::string file_safe(const std::string& name) {
  std::string out;
  for (char c : name) out += std::isalnum(static_cast<unsigned char>(c)) ? c : '_';
  return out;
}

std::string value_axis(const Plan& plan, const std::string& value_name) {
  for (const PlanResponse& response : plan.responses) {
    for (const std::string& name : response.value_names()) {
      if (name != value_name) continue;
      const std::string unit = response.unit();
      return unit.empty() ? name : fmt::format("{} ({})", name, unit);
    }
  }
  return value_name;
}

namespace {

constexpr std::size_t kMaxInteractionFactors = 6;  // 15 panels at most

void effects_chart(const std::string& dir, const PlanResult& r, const ValueAnalysis& a) {
  write_pareto_chart(dir, {"effects_" + file_safe(a.name), fmt::format("Effects on {} (mean at +1 minus mean at -1)", a.name),
                           value_axis(r.plan, a.name), 1.0},
                     *a.effects, a.lenth);
}

void half_normal(const std::string& dir, const PlanResult& r, const ValueAnalysis& a) {
  const std::string name = "halfnormal_" + file_safe(a.name);
  {
    auto out = fmt::output_file(dir + "/" + name + ".dat");
    out.print("# quantile abs_effect label\n");
    for (const doe::HalfNormalPoint& p : doe::half_normal_plot(*a.effects)) {
      out.print("{:.6g} {:.10g} \"{}\"\n", p.quantile, p.abs_effect, p.label);
    }
  }
  write_figure(dir, name, fmt::format(R"gp(set title "Half-normal plot of the effects on {}"
set xlabel "half-normal quantile (dimensionless)"
set ylabel {}
set grid
plot "{}.dat" using 1:2 with points pt 7 ps 1.2 notitle, "" using 1:2:3 with labels offset 1,0.5 left notitle
)gp", a.name, gnuplot_quote("|effect| on " + value_axis(r.plan, a.name)), name));
}

// Mean of `value` over the factorial runs at each level of factor f.
std::vector<double> level_means(const PlanResult& r, std::size_t value, std::size_t f) {
  const std::size_t levels = r.plan.factors[f].level_count();
  std::vector<double> sum(levels, 0.0), count(levels, 0.0);
  for (const PlanRun& run : r.runs) {
    if (run.centre) continue;
    const std::size_t level = r.design->rows.level_index(run.row, f);
    sum[level] += run.values[value], count[level] += 1;
  }
  for (std::size_t l = 0; l < levels; ++l) sum[l] /= count[l];
  return sum;
}

// A factor's axis label: its name and the unit of its parameter ("h (m)"), the name alone for
// labels and free variables.
std::string factor_axis(const PlanResult& r, const PlanFactor& f) {
  if (f.free() || f.categorical() || r.runs.empty()) return gnuplot_quote(f.name);
  const std::string& unit = core::Parameter(f.parameter, r.runs.front().robot.cable_count()).entry().unit;
  return gnuplot_quote(unit.empty() ? f.name : fmt::format("{} ({})", f.name, unit));
}

std::string mean_axis(const PlanResult& r, std::size_t value) {
  return gnuplot_quote("mean " + value_axis(r.plan, r.value_names[value]));
}

std::string level_label(const PlanFactor& f, std::size_t level) {
  return f.categorical() ? f.labels[level] : fmt::format("{:g}", f.levels[level]);
}

void main_effects(const std::string& dir, const PlanResult& r, std::size_t value) {
  const std::string name = "main_" + file_safe(r.value_names[value]);
  std::string plots;
  auto out = fmt::output_file(dir + "/" + name + ".dat");
  out.print("# factor block: level_index mean label\n");
  for (std::size_t f = 0; f < r.plan.factors.size(); ++f) {
    const std::vector<double> means = level_means(r, value, f);
    for (std::size_t l = 0; l < means.size(); ++l) out.print("{} {:.10g} \"{}\"\n", l + 1, means[l], level_label(r.plan.factors[f], l));
    out.print("\n\n");
    plots += fmt::format("set title \"{}\"\nset xlabel {}\nplot \"{}.dat\" index {} using 1:2:xtic(3) with linespoints lw 2 pt 7 notitle\n",
                         r.plan.factors[f].name, factor_axis(r, r.plan.factors[f]), name, f);
  }
  out.close();
  write_figure(dir, name, fmt::format(R"gp(set multiplot layout 1,{} title "Main effects on {}"
set grid
set ylabel {}
{}unset multiplot
)gp", r.plan.factors.size(), r.value_names[value], mean_axis(r, value), plots));
}

void interactions(const std::string& dir, const PlanResult& r, std::size_t value) {
  const std::size_t k = std::min(r.plan.factors.size(), kMaxInteractionFactors);
  if (k < 2) return;
  const std::string name = "interactions_" + file_safe(r.value_names[value]);
  auto out = fmt::output_file(dir + "/" + name + ".dat");
  std::string plots;
  std::size_t block = 0;
  for (std::size_t i = 0; i < k; ++i) {
    for (std::size_t j = i + 1; j < k; ++j) {
      std::map<std::pair<std::size_t, std::size_t>, std::pair<double, double>> cell;  // (level i, level j) -> sum, n
      for (const PlanRun& run : r.runs) {
        if (run.centre) continue;
        auto& c = cell[{r.design->rows.level_index(run.row, i), r.design->rows.level_index(run.row, j)}];
        c.first += run.values[value], c.second += 1;
      }
      std::string lines;
      for (std::size_t lj = 0; lj < r.plan.factors[j].level_count(); ++lj, ++block) {
        for (std::size_t li = 0; li < r.plan.factors[i].level_count(); ++li) {
          const auto it = cell.find({li, lj});
          out.print("{} {} \"{}\"\n", li + 1, it == cell.end() ? "NaN" : fmt::format("{:.10g}", it->second.first / it->second.second),
                    level_label(r.plan.factors[i], li));
        }
        out.print("\n\n");
        lines += fmt::format("{}\"{}.dat\" index {} using 1:2:xtic(3) with linespoints lw 2 title \"{} = {}\"",
                             lines.empty() ? "" : ", ", name, block, r.plan.factors[j].name, level_label(r.plan.factors[j], lj));
      }
      plots += fmt::format("set title \"{} x {}\"\nset xlabel {}\nplot {}\n", r.plan.factors[i].name, r.plan.factors[j].name,
                           factor_axis(r, r.plan.factors[i]), lines);
    }
  }
  out.close();
  const std::size_t panels = k * (k - 1) / 2, columns = std::min<std::size_t>(panels, 3);
  write_figure(dir, name, fmt::format(R"gp(set multiplot layout {},{} title "Interaction plots of {} (means; parallel lines: no interaction)"
set grid
set key font ",8"
set ylabel {}
{}unset multiplot
)gp", (panels + columns - 1) / columns, columns, r.value_names[value], mean_axis(r, value),
                                      plots));
}

}  // namespace

namespace {

// The fitted surface's contours over the first two factors (the others at the optimum), with
// the design points, the optimum and the line of optima; and the residuals against the fit.
void surface_chart(const std::string& dir, const PlanResult& r, const ValueAnalysis& a) {
  const SurfaceAnalysis& s = *a.surface;
  const std::string name = "surface_" + file_safe(a.name);
  const PlanFactor &fx = r.plan.factors[0], &fy = r.plan.factors[1];
  {
    auto out = fmt::output_file(dir + "/" + name + ".dat");
    out.print("# {} {} fitted\n", fx.name, fy.name);
    for (int i = 0; i <= 40; ++i) {
      for (int j = 0; j <= 40; ++j) {
        Eigen::VectorXd x = s.optimum.x;
        x[0] = -1.0 + i / 20.0, x[1] = -1.0 + j / 20.0;
        out.print("{:.10g} {:.10g} {:.10g}\n", natural_level(fx, x[0]), natural_level(fy, x[1]), s.fit.predict(x));
      }
      out.print("\n");
    }
    out.print("\n\n# design points\n");
    for (const PlanRun& run : r.runs) out.print("{} {}\n", run.levels[0], run.levels[1]);
    const Eigen::VectorXd best = natural_point(r.plan, s.optimum.x);
    out.print("\n\n# optimum\n{:.10g} {:.10g}\n", best[0], best[1]);
    out.print("\n\n# residuals: fitted residual\n");
    for (Eigen::Index i = 0; i < s.fit.residuals.size(); ++i) out.print("{:.10g} {:.10g}\n", s.fit.fitted[i], s.fit.residuals[i]);
  }
  const std::string line = s.line ? fmt::format(", {} + {} * x with lines lw 2 dt 2 lc rgb \"black\" title \"line of optima\"",
                                                natural_line(r.plan, *s.line).first, natural_line(r.plan, *s.line).second)
                                  : "";
  write_figure(dir, name, fmt::format(R"gp(set multiplot layout 1,2 title "Second-order model of {}"
set view map
set contour base
set cntrparam levels 12
unset surface
set table "{}_contours.dat"
splot "{}.dat" index 0 using 1:2:3
unset table
set xlabel {}
set ylabel {}
set xrange [{}:{}]
set yrange [{}:{}]
set key below
plot "{}.dat" index 0 using 1:2:3 with image notitle, "{}_contours.dat" using 1:2 with lines lc rgb "white" notitle,      "{}.dat" index 1 using 1:2 with points pt 7 lc rgb "black" title "runs",      "{}.dat" index 2 using 1:2 with points pt 3 ps 3 lw 3 lc rgb "red" title "optimum"{}
unset xrange
unset yrange
set autoscale
set xlabel "fitted"
set ylabel "residual"
set grid
plot "{}.dat" index 3 using 1:2 with points pt 7 notitle, 0 with lines lc rgb "gray" notitle
unset multiplot
)gp", a.name, name, name, gnuplot_quote(fx.name), gnuplot_quote(fy.name), fx.levels[0], fx.levels[1], fy.levels[0],
                                       fy.levels[1], name, name, name, name, line, name));
}

}  // namespace

void write_plan_figures(const std::string& dir, const PlanResult& r) {
  for (std::size_t v = 0; v < r.analyses.size(); ++v) {
    const ValueAnalysis& a = r.analyses[v];
    if (!a.not_analysed.empty()) continue;
    if (a.surface) {
      if (r.plan.factors.size() >= 2) surface_chart(dir, r, a);
      continue;
    }
    if (a.effects) {
      effects_chart(dir, r, a);
      half_normal(dir, r, a);
    }
    main_effects(dir, r, v);
    interactions(dir, r, v);
  }
}

}  // namespace cdpr::studies
