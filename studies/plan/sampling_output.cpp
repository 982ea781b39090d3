#include "studies/plan/expectation_output.hpp"
#include "studies/plan/sampling_output.hpp"

#include <fmt/format.h>
#include <fmt/os.h>
#include <fmt/ranges.h>

#include "studies/output/gnuplot.hpp"
#include "studies/plan/plan_figures.hpp"

namespace cdpr::studies {

namespace {

nlohmann::json sobol_index_json(const sensitivity::SobolIndex& s) {
  return {{"S", s.S}, {"S_low", s.S_low}, {"S_high", s.S_high}, {"ST", s.ST}, {"ST_low", s.ST_low}, {"ST_high", s.ST_high}};
}

nlohmann::json statistics_json(const sensitivity::SampleStatistics& s) {
  return {{"n", s.n}, {"mean", s.mean}, {"sd", s.sd}, {"min", s.min}, {"p05", s.p05}, {"median", s.median},
          {"p95", s.p95}, {"max", s.max}, {"histogram", {{"from", s.min}, {"bin_width", s.bin_width}, {"counts", s.counts}}}};
}

}  // namespace

nlohmann::json sampling_design_json(const PlanResult& r) {
  const PlanDesign& d = r.plan.design;
  nlohmann::json out = {{"type", to_string(d.type)}, {"runs", r.runs.size()}, {"samples", d.samples}, {"seed", d.seed}};
  nlohmann::json factors = nlohmann::json::object();
  for (const PlanFactor& f : r.plan.factors) factors[f.name] = f.distribution->describe();
  out["distributions"] = factors;
  if (d.type == DesignType::kSobol) {
    out["note"] = "Saltelli design from Sobol' points: A, B and AB_i (N (d + 2) runs); S_i by Saltelli 2010, ST_i by "
                  "Jansen; 95 % percentile bootstrap intervals";
    out["bootstrap"] = d.bootstrap;
  }
  if (d.type == DesignType::kMorris) {
    out["levels"] = d.levels;
    out["note"] = "Morris trajectories (r (d + 1) runs); elementary effects per unit of each factor's quantile scale";
  }
  return out;
}

void add_sampling_analyses(const PlanResult& r, nlohmann::json* out) {
  for (const ValueAnalysis& a : r.analyses) {
    if (!a.not_analysed.empty()) (*out)["not_analysed"][a.name] = a.not_analysed;
    if (a.statistics) (*out)["statistics"][a.name] = statistics_json(*a.statistics);
    if (a.sobol) {
      nlohmann::json per = nlohmann::json::object();
      for (std::size_t f = 0; f < r.plan.factors.size(); ++f) per[r.plan.factors[f].name] = sobol_index_json(a.sobol->indices[f]);
      (*out)["sobol"][a.name] = per;
      nlohmann::json convergence = nlohmann::json::array();
      for (const sensitivity::SobolConvergence& c : a.sobol->convergence) {
        nlohmann::json step = {{"n", c.n}};
        for (std::size_t f = 0; f < r.plan.factors.size(); ++f) step[r.plan.factors[f].name] = sobol_index_json(c.indices[f]);
        convergence.push_back(step);
      }
      (*out)["sobol_convergence"][a.name] = convergence;
    }
    if (a.morris) {
      nlohmann::json per = nlohmann::json::object();
      for (std::size_t f = 0; f < r.plan.factors.size(); ++f) {
        const sensitivity::MorrisIndex& m = (*a.morris)[f];
        per[r.plan.factors[f].name] = {{"mu_star", m.mu_star}, {"sigma", m.sigma}, {"mu", m.mu}};
      }
      (*out)["morris"][a.name] = per;
    }
  }
}

namespace {

std::string value_markdown(const PlanResult& r, const ValueAnalysis& a) {
  std::string md = fmt::format("## {}\n\n", a.name);
  if (a.statistics) {
    const sensitivity::SampleStatistics& s = *a.statistics;
    md += fmt::format("Over {} runs: mean {:.6g}, sd {:.4g}, min {:.6g}, 5 % {:.6g}, median {:.6g}, 95 % {:.6g}, max {:.6g}.\n\n",
                      s.n, s.mean, s.sd, s.min, s.p05, s.median, s.p95, s.max);
  }
  if (!a.not_analysed.empty()) md += "Not analysed: " + a.not_analysed + ".\n\n";
  const std::string f = file_safe(a.name);
  if (a.sobol) {
    md += "| factor | S | 95 % interval | ST | 95 % interval |\n|---|---|---|---|---|\n";
    for (std::size_t i = 0; i < r.plan.factors.size(); ++i) {
      const sensitivity::SobolIndex& s = a.sobol->indices[i];
      md += fmt::format("| {} | {:.4f} | [{:.4f}, {:.4f}] | {:.4f} | [{:.4f}, {:.4f}] |\n", r.plan.factors[i].name, s.S, s.S_low,
                        s.S_high, s.ST, s.ST_low, s.ST_high);
    }
    md += fmt::format("\n![Sobol' indices](sobol_{0}.png) ![convergence](convergence_{0}.png)\n\n", f);
  }
  if (a.morris) {
    md += "| factor | mu* | sigma | mu |\n|---|---|---|---|\n";
    for (std::size_t i = 0; i < r.plan.factors.size(); ++i) {
      const sensitivity::MorrisIndex& m = (*a.morris)[i];
      md += fmt::format("| {} | {:.4g} | {:.4g} | {:+.4g} |\n", r.plan.factors[i].name, m.mu_star, m.sigma, m.mu);
    }
    md += fmt::format("\n![Morris](morris_{}.png)\n\n", f);
  }
  if (a.statistics) md += fmt::format("![histogram](histogram_{}.png)\n\n", f);
  return md;
}

void sobol_chart(const std::string& dir, const PlanResult& r, const ValueAnalysis& a) {
  const std::string name = "sobol_" + file_safe(a.name);
  {
    auto out = fmt::output_file(dir + "/" + name + ".dat");
    out.print("# factor S S_low S_high ST ST_low ST_high\n");
    for (std::size_t i = 0; i < r.plan.factors.size(); ++i) {
      const sensitivity::SobolIndex& s = a.sobol->indices[i];
      out.print("\"{}\" {:.6g} {:.6g} {:.6g} {:.6g} {:.6g} {:.6g}\n", r.plan.factors[i].name, s.S, s.S_low, s.S_high, s.ST,
                s.ST_low, s.ST_high);
    }
  }
  write_figure(dir, name, fmt::format(R"gp(set title "Sobol' indices of {} (95 % bootstrap intervals)"
set style data histograms
set style histogram errorbars gap 2 lw 1
set style fill solid 0.6 border -1
set grid ytics
set yrange [*:*]
set xzeroaxis
set xlabel "factor"
set ylabel "Sobol' index (fraction of the variance)"
plot "{}.dat" using 2:3:4:xtic(1) title "first order S", "" using 5:6:7 title "total ST"
)gp", a.name, name));
}

void convergence_chart(const std::string& dir, const PlanResult& r, const ValueAnalysis& a) {
  const std::string name = "convergence_" + file_safe(a.name);
  {
    auto out = fmt::output_file(dir + "/" + name + ".dat");
    out.print("# n, then S ST of each factor\n");
    for (const sensitivity::SobolConvergence& c : a.sobol->convergence) {
      out.print("{}", c.n);
      for (const sensitivity::SobolIndex& s : c.indices) out.print(" {:.6g} {:.6g}", s.S, s.ST);
      out.print("\n");
    }
  }
  std::vector<std::string> lines;
  for (std::size_t i = 0; i < r.plan.factors.size(); ++i) {
    lines.push_back(fmt::format("\"{}.dat\" using 1:{} with linespoints lc {} title \"ST {}\"", name, 3 + 2 * i, i + 1,
                                r.plan.factors[i].name));
    lines.push_back(fmt::format("\"{}.dat\" using 1:{} with linespoints dashtype 2 lc {} title \"S {}\"", name, 2 + 2 * i,
                                i + 1, r.plan.factors[i].name));
  }
  write_figure(dir, name, fmt::format(R"gp(set title "Convergence of the Sobol' indices of {} with N"
set logscale x 2
set xlabel "N (base samples)"
set ylabel "Sobol' index (fraction of the variance)"
set grid
plot {}
)gp", a.name, fmt::join(lines, ", ")));
}

void morris_chart(const std::string& dir, const PlanResult& r, const ValueAnalysis& a) {
  const std::string name = "morris_" + file_safe(a.name);
  {
    auto out = fmt::output_file(dir + "/" + name + ".dat");
    out.print("# factor mu_star sigma\n");
    for (std::size_t i = 0; i < r.plan.factors.size(); ++i) {
      out.print("\"{}\" {:.6g} {:.6g}\n", r.plan.factors[i].name, (*a.morris)[i].mu_star, (*a.morris)[i].sigma);
    }
  }
  write_figure(dir, name, fmt::format(R"gp(set title "Morris screening of {}: mu* against sigma"
set xlabel {}
set ylabel {}
set grid
set offsets graph 0.05, graph 0.15, graph 0.1, graph 0.05
plot "{}.dat" using 2:3 with points pt 7 ps 1.5 notitle, "" using 2:3:1 with labels offset 1,1 left notitle
)gp", a.name, gnuplot_quote("mu*: mean |elementary effect| on " + value_axis(r.plan, a.name)),
                                      gnuplot_quote("sigma of the elementary effects on " + value_axis(r.plan, a.name)), name));
}

void histogram_chart(const std::string& dir, const PlanResult& r, const ValueAnalysis& a) {
  const std::string name = "histogram_" + file_safe(a.name);
  const sensitivity::SampleStatistics& s = *a.statistics;
  {
    auto out = fmt::output_file(dir + "/" + name + ".dat");
    out.print("# bin_centre count\n");
    for (std::size_t k = 0; k < s.counts.size(); ++k) out.print("{:.10g} {}\n", s.min + (k + 0.5) * s.bin_width, s.counts[k]);
  }
  write_figure(dir, name, fmt::format(R"gp(set title "Distribution of {} over {} runs (mean {:.4g}, sd {:.3g})"
set style fill solid 0.6 border -1
set boxwidth {:.10g}
set grid ytics
set xlabel {}
set ylabel "runs"
plot "{}.dat" using 1:2 with boxes notitle
)gp", a.name, s.n, s.mean, s.sd, s.bin_width > 0 ? 0.9 * s.bin_width : 1.0, gnuplot_quote(value_axis(r.plan, a.name)), name));
}

}  // namespace

std::string sampling_report_markdown(const PlanResult& r) {
  std::string md = fmt::format("# Plan {}\n\nFrom `{}`{}. Design: {}, {} runs (samples = {}, seed {}).\n\n", r.plan.name,
                               r.plan.source, r.plan.robot.empty() ? "" : fmt::format(" on robot `{}`", r.plan.robot),
                               to_string(r.plan.design.type), r.runs.size(), r.plan.design.samples, r.plan.design.seed);
  md += "| factor | parameter | distribution |\n|---|---|---|\n";
  for (const PlanFactor& f : r.plan.factors) {
    md += fmt::format("| {} | {} | {} |\n", f.name, f.free() ? "(free variable)" : f.parameter, f.distribution->describe());
  }
  md += "\nEvery run is a row of `runs.csv`.\n\n";
  md += expectations_markdown(r.expectations);
  for (const ValueAnalysis& a : r.analyses) md += value_markdown(r, a);
  return md;
}

void write_sampling_figures(const std::string& dir, const PlanResult& r) {
  for (const ValueAnalysis& a : r.analyses) {
    if (a.sobol) {
      sobol_chart(dir, r, a);
      convergence_chart(dir, r, a);
    }
    if (a.morris) morris_chart(dir, r, a);
    if (a.statistics) histogram_chart(dir, r, a);
  }
}

}  // namespace cdpr::studies
