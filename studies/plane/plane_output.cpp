#include "studies/plane/plane_output.hpp"

#include <fmt/format.h>
#include <fmt/os.h>
#include <fmt/ostream.h>

#include <cmath>
#include <filesystem>
#include <limits>

#include "studies/output/gnuplot.hpp"
#include "studies/output/json_output.hpp"
#include "studies/output/records_csv.hpp"

namespace cdpr::studies {

namespace {

nlohmann::json xy_json(const std::optional<double>& present, const Eigen::Vector2d& at) {
  return present ? nlohmann::json({at.x(), at.y()}) : nlohmann::json();
}

double last_x(const core::GridSpec& g) { return g.node(g.n[0] - 1, 0, 0).x(); }
double last_y(const core::GridSpec& g) { return g.node(0, g.n[1] - 1, 0).y(); }

}  // namespace

nlohmann::json plane_summary_json(const PlaneSummary& s) {
  nlohmann::json sets = nlohmann::json::object();
  for (const auto& [label, count] : s.chosen_sets) sets[label] = count;
  const core::GridSpec& g = s.grid;
  nlohmann::json j = {{"study", "plane"},
          {"configuration", s.configuration},
          {"z", s.z},
          {"grid", {{"nx", g.n[0]}, {"ny", g.n[1]}, {"x", {g.origin.x(), last_x(g)}}, {"y", {g.origin.y(), last_y(g)}}}},
          {"points", g.size()},
          {"feasible_points", s.counts.feasible()},
          {"statuses", status_counts_json(s.counts)},
          {"min_error", optional_json(s.min_error)},
          {"min_at", xy_json(s.min_error, s.min_at)},
          {"max_error", optional_json(s.max_error)},
          {"max_at", xy_json(s.max_error, s.max_at)},
          {"centre_error", optional_json(s.centre_error)},
          {"corner_error", optional_json(s.corner_error)},
          {"corner_radius", kCornerRadius},
          {"chosen_sets", sets},
          {"note", "aggregates over feasible points only; the others are counted in statuses"}};
  add_orientation_errors(s.orientation, &j);
  return j;
}

namespace {

// Codes of the chosen sets for the set map, in label order.
std::map<std::string, int> set_codes(const PlaneSummary& s) {
  std::map<std::string, int> codes;
  int code = 0;
  for (const auto& entry : s.chosen_sets) codes[entry.first] = code++;
  return codes;
}

// One block per row for gnuplot, NaN where infeasible; a rigid platform's orientation error
// (mrad) as a fifth column.
void write_grid_data(const std::string& path, const PlaneResult& result) {
  const core::GridSpec& grid = result.summary.grid;
  const std::map<std::string, int> codes = set_codes(result.summary);
  const bool rigid = result.summary.orientation.has_value();
  auto out = fmt::output_file(path);
  out.print("# x y error_mm set_code{} (NaN: not feasible)\n", rigid ? " orientation_error_mrad" : "");
  for (int j = 0; j < grid.n[1]; ++j) {
    for (int i = 0; i < grid.n[0]; ++i) {
      const PointRecord& r = result.records[grid.index(i, j, 0)];
      if (r.feasible()) {
        out.print("{:.6g} {:.6g} {:.9g} {}", r.p_des.x(), r.p_des.y(), r.error * 1e3, codes.at(set_label(r)));
        if (rigid) out.print(" {:.9g}", r.orientation_error * 1e3);
      } else {
        out.print("{:.6g} {:.6g} NaN NaN{}", r.p_des.x(), r.p_des.y(), rigid ? " NaN" : "");
      }
      out.print("\n");
    }
    out.print("\n");
  }
}

// A map of one column of plane_grid.dat with iso-contours.
std::string contour_map(const std::string& title, int column, const char* label_format, const std::string& cblabel) {
  return fmt::format(R"gp(set title "{0}"
set pm3d map
set contour base
set cntrparam levels auto 12
set cntrlabel onecolor format "{1}"
set palette rgbformulae 33,13,10
set cblabel "{2}"
splot "plane_grid.dat" using 1:2:{3} with pm3d notitle, \
      "plane_grid.dat" using 1:2:{3} with lines nosurface lc rgb "black" notitle
)gp", title, label_format, cblabel, column);
}

void plot_plane(const std::string& dir, const PlaneSummary& s) {
  const std::map<std::string, int> codes = set_codes(s);
  std::string set_tics;
  for (const auto& [label, c] : codes) set_tics += fmt::format("{}\"{}\" {}", set_tics.empty() ? "" : ", ", label, c);
  const core::GridSpec& g = s.grid;
  const std::string common = fmt::format(R"gp(set view map
set size ratio -1
set xlabel "x (m)"
set ylabel "y (m)"
set xrange [{:g}:{:g}]
set yrange [{:g}:{:g}]
)gp", g.origin.x(), last_x(g), g.origin.y(), last_y(g));
  write_figure(dir, "plane_error", common + contour_map(fmt::format("{} ||dp|| (mm) at z = {:g} m (Fig. 12)", s.configuration, s.z),
                                                      3, "%.0f", "||dp|| (mm)"));
  write_figure(dir, "plane_sets", common + fmt::format(R"gp(set title "{} chosen three-cable set at z = {:g} m (Fig. 9)"
set palette maxcolors {}
set cbrange [-0.5:{}.5]
set cbtics ({})
set cblabel "three-cable set (its cable numbers)"
set view map
set pm3d map corners2color c1
splot "plane_grid.dat" using 1:2:4 with pm3d notitle
)gp", s.configuration, s.z, std::max<std::size_t>(codes.size(), 1),
      std::max<int>(static_cast<int>(codes.size()) - 1, 0), set_tics));
  if (s.orientation) {  // a rigid platform's orientation error, as the position error's map
    write_figure(dir, "plane_orientation_error",
                 common + contour_map(fmt::format("{} orientation error (mrad) at z = {:g} m", s.configuration, s.z), 5,
                                      "%.1f", "angle of R_des^T R (mrad)"));
  }
}

}  // namespace

void write_plane(const StudyContext& ctx, const PlaneResult& result, const nlohmann::json& summary) {
  std::filesystem::create_directories(ctx.out_dir);
  const std::string& name = result.summary.configuration;
  ctx.timed(name + " plane.csv, plane_grid.dat, summary.json (files)", [&] {
    write_records_csv(ctx.out_dir + "/plane.csv", result.records);
    write_grid_data(ctx.out_dir + "/plane_grid.dat", result);
    write_summary_json(ctx.out_dir, summary);
  });
  ctx.timed(name + " plane figures (data and scripts)", [&] { plot_plane(ctx.out_dir, result.summary); });
  if (ctx.log) {
    const PlaneSummary& s = result.summary;
    if (!s.min_error) {  // no feasible node: say so rather than print infinities
      fmt::print(*ctx.log, "{} plane z = {:g}: 0/{} feasible ({})\n", s.configuration, s.z, result.records.size(),
                 status_counts_json(s.counts).dump());
      return;
    }
    fmt::print(*ctx.log,
               "{} plane z = {:g}: {}/{} feasible; error {:.1f} mm at ({:.2f}, {:.2f}) to {:.1f} mm at "
               "({:.2f}, {:.2f}); centre {:.1f} mm\n",
               s.configuration, s.z, s.counts.feasible(), result.records.size(), s.min_error.value_or(INFINITY) * 1e3,
               s.min_at.x(), s.min_at.y(), s.max_error.value_or(-INFINITY) * 1e3, s.max_at.x(), s.max_at.y(),
               s.centre_error.value_or(NAN) * 1e3);
  }
}

}  // namespace cdpr::studies
