#include "studies/path/path_output.hpp"

#include <fmt/format.h>
#include <fmt/ostream.h>

#include <filesystem>

#include "studies/output/gnuplot.hpp"
#include "studies/output/json_output.hpp"
#include "studies/output/records_csv.hpp"

namespace cdpr::studies {

nlohmann::json path_summary_json(const PathSummary& s) {
  nlohmann::json j = {{"study", "path"},
          {"configuration", s.configuration},
          {"from", vec3_json(s.from)},
          {"to", vec3_json(s.to)},
          {"path_length", s.path_length},
          {"spacing", s.spacing},
          {"points", s.points},
          {"reached_length", s.reached_length},
          {"reached_from", s.reached_from},
          {"feasible_runs", s.feasible_runs},
          {"min_error", optional_json(s.min_error)},
          {"min_error_at", optional_json(s.min_error_at)},
          {"max_error", optional_json(s.max_error)},
          {"max_error_at", optional_json(s.max_error_at)},
          {"statuses", status_counts_json(s.counts)},
          {"note", "errors over the reached part only: the longest unbroken run of feasible points; every "
                   "point and its status is in path.csv"}};
  add_orientation_errors(s.orientation, &j);
  return j;
}

namespace {

void plot_path(const std::string& dir, const PathSummary& s) {
  const double end = s.min_error ? s.reached_from + s.reached_length : 0.0;
  write_figure(dir, "path_error", fmt::format(R"gp(set title "{} path error (Fig. 10): ({:g},{:g},{:g}) -> ({:g},{:g},{:g})"
set xlabel "s along the path (m)"
set ylabel "||dp|| (mm)"
set grid
set datafile separator ","
set arrow from {:g}, graph 0 to {:g}, graph 1 nohead dashtype 2 lc rgb "red"
plot "path.csv" using 1:(stringcolumn(13) eq "converged" ? $8*1000 : NaN) with lines lw 2 title "feasible", \
     "path.csv" using 1:(stringcolumn(13) ne "converged" ? $8*1000 : NaN) with points pt 7 ps 0.3 lc rgb "gray" title "infeasible (status in path.csv)"
)gp",
      s.configuration, s.from.x(), s.from.y(), s.from.z(), s.to.x(), s.to.y(), s.to.z(), end, end));
  if (!s.orientation) return;
  write_figure(dir, "path_orientation_error", fmt::format(R"gp(set title "{} orientation error along the path"
set xlabel "s along the path (m)"
set ylabel "angle of R_des^T R (mrad)"
set grid
set datafile separator ","
plot "path.csv" using 1:(stringcolumn(13) eq "converged" ? $16*1000 : NaN) with lines lw 2 title "feasible"
)gp", s.configuration));
}

}  // namespace

void write_path(const StudyContext& ctx, const PathResult& result, const nlohmann::json& summary) {
  std::filesystem::create_directories(ctx.out_dir);
  const std::string& name = result.summary.configuration;
  ctx.timed(name + " path.csv, summary.json (files)", [&] {
    write_records_csv(ctx.out_dir + "/path.csv", result.records, "s", result.s);
    write_summary_json(ctx.out_dir, summary);
  });
  ctx.timed(name + " path figure (data and script)", [&] { plot_path(ctx.out_dir, result.summary); });
  if (ctx.log) {
    const PathSummary& s = result.summary;
    fmt::print(*ctx.log, "{} path: {} points over {:.3f} m; reached {:.3f} m; error {:.1f} to {:.1f} mm\n",
               s.configuration, s.points, s.path_length, s.reached_length,
               s.min_error.value_or(NAN) * 1e3, s.max_error.value_or(NAN) * 1e3);
  }
}

}  // namespace cdpr::studies
