#include "studies/output/pareto_chart.hpp"

#include <fmt/format.h>
#include <fmt/os.h>

#include <algorithm>
#include <cmath>
#include <vector>

#include "studies/output/gnuplot.hpp"

namespace cdpr::studies {

namespace {

// Writes the sorted table; returns the largest |effect| (scaled), which sizes the x axis.
double write_sorted_effects(const std::string& path, const ParetoChart& chart, const doe::EffectTable& effects) {
  std::vector<doe::EffectEstimate> sorted = effects.effects;
  std::stable_sort(sorted.begin(), sorted.end(), [](const doe::EffectEstimate& a, const doe::EffectEstimate& b) {
    return std::abs(a.value) > std::abs(b.value);
  });
  auto out = fmt::output_file(path);
  out.print("# rank abs_effect effect label: effects on {}, by |effect|\n", chart.quantity);
  double largest = 0.0;
  for (std::size_t i = 0; i < sorted.size(); ++i) {
    const double value = sorted[i].value * chart.scale;
    largest = std::max(largest, std::abs(value));
    out.print("{} {:.10g} {:.10g} {}\n", i + 1, std::abs(value), value, gnuplot_quote(sorted[i].label));
  }
  return largest;
}

// The ME and SME lines, and their key entries (an arrow has none of its own).
struct LenthLines {
  std::string arrows, keys;
};

LenthLines lenth_lines(const doe::LenthResult& lenth, double scale) {
  const double me = lenth.me * scale, sme = lenth.sme * scale;
  return {fmt::format("set arrow from {0:.10g}, graph 0 to {0:.10g}, graph 1 nohead front dashtype 2 lw 2 lc rgb \"red\"\n"
                      "set arrow from {1:.10g}, graph 0 to {1:.10g}, graph 1 nohead front dashtype 3 lw 2 lc rgb \"black\"\n",
                      me, sme),
          fmt::format(", keyentry with lines dashtype 2 lw 2 lc rgb \"red\" title \"Lenth ME = {:.4g}\""
                      ", keyentry with lines dashtype 3 lw 2 lc rgb \"black\" title \"SME = {:.4g}\"",
                      me, sme)};
}

}  // namespace

bool write_pareto_chart(const std::string& dir, const ParetoChart& chart, const doe::EffectTable& effects,
                        const std::optional<doe::LenthResult>& lenth) {
  double largest = write_sorted_effects(dir + "/" + chart.name + ".dat", chart, effects);
  const LenthLines lines = lenth ? lenth_lines(*lenth, chart.scale) : LenthLines{};
  if (lenth) largest = std::max(largest, lenth->sme * chart.scale);
  // Room right of the longest bar (or the SME line) for its signed value.
  const double x_max = largest > 0.0 ? 1.2 * largest : 1.0;
  const std::string data = gnuplot_quote(chart.name + ".dat");
  return write_figure(dir, chart.name, fmt::format(R"gp(set title {0}
set xlabel {1}
set ylabel "effect (largest on top)"
set xrange [0:{2:.10g}]
set yrange [{3:g}:0.4]
set ytics scale 0
set grid xtics
set style fill solid 0.7 border -1
{4}plot {5} using ($3 >= 0 ? $2 / 2 : NaN):1:($2 / 2):(0.35) with boxxyerror lc rgb "#4477aa" title "positive effect", \
     {5} using ($3 < 0 ? $2 / 2 : NaN):1:($2 / 2):(0.35) with boxxyerror lc rgb "#ee7733" title "negative effect", \
     {5} using 2:1:(sprintf("  %+.4g", $3)):ytic(4) with labels left notitle{6}
)gp",
                                                   gnuplot_quote(chart.title), gnuplot_quote("|effect| on " + chart.quantity),
                                                   x_max, static_cast<double>(effects.effects.size()) + 0.6, lines.arrows, data, lines.keys));
}

}  // namespace cdpr::studies
