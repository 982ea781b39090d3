#include "studies/section3/plane_study.hpp"

#include <fmt/format.h>
#include <fmt/os.h>
#include <fmt/ostream.h>

#include <cmath>
#include <filesystem>
#include <limits>
#include <map>

#include "core/frame.hpp"
#include "core/workspace.hpp"
#include "studies/output/gnuplot.hpp"
#include "studies/output/paper_comparison.hpp"
#include "studies/output/records_csv.hpp"
#include "studies/paper_values.hpp"

namespace cdpr::studies {

namespace {

// Distance in top view to the nearest pulley.
double distance_to_corner(const core::Robot& robot, const core::Vec3& p) {
  double d = std::numeric_limits<double>::infinity();
  for (const core::Vec3& a : robot.pulleys) d = std::min(d, std::hypot(p.x() - a.x(), p.y() - a.y()));
  return d;
}

}  // namespace

core::GridSpec plane_grid(const core::Robot& robot, const PlaneSettings& settings) {
  if (settings.n < 2) {
    throw std::invalid_argument(fmt::format("plane grid n = {} must be at least 2", settings.n));
  }
  const core::Frame frame(robot);
  const core::Vec3& lo = frame.box_min();
  const core::Vec3& hi = frame.box_max();
  const double ceiling = frame.ceiling();
  if (!std::isfinite(settings.z) || settings.z < lo.z() || settings.z > ceiling) {
    throw std::invalid_argument(fmt::format(
        "plane z = {} m is outside the frame of robot \"{}\": limits [{}, {}] m", settings.z,
        robot.name, lo.z(), ceiling));
  }
  core::GridSpec grid;
  grid.origin = core::Vec3(lo.x(), lo.y(), settings.z);
  grid.n = {settings.n, settings.n, 1};
  grid.spacing = core::Vec3((hi.x() - lo.x()) / (settings.n - 1), (hi.y() - lo.y()) / (settings.n - 1), 0.0);
  return grid;
}

nlohmann::json run_plane_study(const StudyContext& ctx, const PlaneSettings& settings) {
  const core::GridSpec grid = plane_grid(ctx.robot, settings);
  std::filesystem::create_directories(ctx.out_dir);
  const std::vector<PointRecord> records = ctx.evaluate("plane", grid.nodes());
  write_records_csv(ctx.out_dir + "/plane.csv", records);

  // Centre: the top-view centroid of the pulleys.
  const core::Vec3 centroid = core::Frame(ctx.robot).centre();

  double min_error = std::numeric_limits<double>::infinity(), max_error = -min_error;
  core::Vec3 min_at = core::Vec3::Zero(), max_at = core::Vec3::Zero();
  double centre_error = std::numeric_limits<double>::quiet_NaN();
  double centre_distance = std::numeric_limits<double>::infinity();
  double corner_sum = 0.0;
  std::size_t corner_count = 0;
  constexpr double kCornerRadius = 0.75;  // m, "towards the corners"
  std::map<std::string, int> set_codes;
  std::map<std::string, std::size_t> set_counts;
  for (const PointRecord& r : records) {
    if (!r.feasible()) continue;
    if (r.error < min_error) min_error = r.error, min_at = r.p_des;
    if (r.error > max_error) max_error = r.error, max_at = r.p_des;
    const double dc = std::hypot(r.p_des.x() - centroid.x(), r.p_des.y() - centroid.y());
    if (dc < centre_distance) centre_distance = dc, centre_error = r.error;
    if (distance_to_corner(ctx.robot, r.p_des) < kCornerRadius) corner_sum += r.error, ++corner_count;
    const std::string label = set_label(r);
    set_codes.emplace(label, 0);
    ++set_counts[label];
  }
  int code = 0;
  for (auto& entry : set_codes) entry.second = code++;

  // Grid file for gnuplot: one block per row, NaN where infeasible.
  {
    auto out = fmt::output_file(ctx.out_dir + "/plane_grid.dat");
    out.print("# x y error_mm set_code (NaN: not feasible)\n");
    for (int j = 0; j < grid.n[1]; ++j) {
      for (int i = 0; i < grid.n[0]; ++i) {
        const PointRecord& r = records[grid.index(i, j, 0)];
        if (r.feasible()) {
          out.print("{:.6g} {:.6g} {:.9g} {}\n", r.p_des.x(), r.p_des.y(), r.error * 1e3,
                    set_codes.at(set_label(r)));
        } else {
          out.print("{:.6g} {:.6g} NaN NaN\n", r.p_des.x(), r.p_des.y());
        }
      }
      out.print("\n");
    }
  }
  const StatusCounts counts = count_statuses(records);
  const bool any = counts.feasible() > 0;
  auto number = [&](double v) { return any ? nlohmann::json(v) : nlohmann::json(); };
  nlohmann::json sets = nlohmann::json::object();
  for (const auto& [label, count] : set_counts) sets[label] = count;
  nlohmann::json summary = {
      {"study", "plane"},
      {"configuration", ctx.configuration()},
      {"z", settings.z},
      {"grid", {{"nx", grid.n[0]}, {"ny", grid.n[1]}, {"x", {grid.origin.x(), grid.node(grid.n[0] - 1, 0, 0).x()}},
                {"y", {grid.origin.y(), grid.node(0, grid.n[1] - 1, 0).y()}}}},
      {"points", records.size()},
      {"feasible_points", counts.feasible()},
      {"statuses", status_counts_json(counts)},
      {"min_error", number(min_error)},
      {"min_at", any ? nlohmann::json({min_at.x(), min_at.y()}) : nlohmann::json()},
      {"max_error", number(max_error)},
      {"max_at", any ? nlohmann::json({max_at.x(), max_at.y()}) : nlohmann::json()},
      {"centre_error", number(centre_error)},
      {"corner_error", corner_count ? nlohmann::json(corner_sum / corner_count) : nlohmann::json()},
      {"corner_radius", kCornerRadius},
      {"chosen_sets", sets},
      {"note", "aggregates over feasible points only; the others are counted in statuses"}};
  if (const auto fig12 = paper::fig12(ctx.robot.name, ctx.robot.pulley.joint);
      fig12 && std::abs(settings.z - 2.5) < 1e-12 && any) {
    summary["paper"]["centre_error"] = beside_paper(centre_error, fig12->centre, "paper Fig. 12");
    const bool sr = ctx.robot.pulley.joint == core::Joint::kSR;
    summary["paper"][sr ? "max_error" : "min_error"] =
        beside_paper(sr ? max_error : min_error, fig12->extreme, "paper Fig. 12");
  }
  write_json(ctx.out_dir + "/summary.json", summary);

  std::string set_tics;
  for (const auto& [label, c] : set_codes) set_tics += fmt::format("{}\"{}\" {}", set_tics.empty() ? "" : ", ", label, c);
  const std::string common = fmt::format(R"gp(set view map
set size ratio -1
set xlabel "x (m)"
set ylabel "y (m)"
set xrange [{:g}:{:g}]
set yrange [{:g}:{:g}]
)gp", grid.origin.x(), grid.node(grid.n[0] - 1, 0, 0).x(), grid.origin.y(), grid.node(0, grid.n[1] - 1, 0).y());
  write_figure(ctx.out_dir, "plane_error", common + fmt::format(R"gp(set title "{} ||dp|| (mm) at z = {:g} m (Fig. 12)"
set pm3d map
set contour base
set cntrparam levels auto 12
set cntrlabel onecolor format "%.0f"
set palette rgbformulae 33,13,10
set cblabel "||dp|| (mm)"
splot "plane_grid.dat" using 1:2:3 with pm3d notitle, \
      "plane_grid.dat" using 1:2:3 with lines nosurface lc rgb "black" notitle
)gp", ctx.configuration(), settings.z));
  write_figure(ctx.out_dir, "plane_sets", common + fmt::format(R"gp(set title "{} chosen three-cable set at z = {:g} m (Fig. 9)"
set palette maxcolors {}
set cbrange [-0.5:{}.5]
set cbtics ({})
plot "plane_grid.dat" using 1:2:4 with image notitle
)gp", ctx.configuration(), settings.z, std::max<std::size_t>(set_codes.size(), 1),
      std::max<int>(static_cast<int>(set_codes.size()) - 1, 0), set_tics));

  if (ctx.log) {
    fmt::print(*ctx.log,
               "{} plane z = {:g}: {}/{} feasible; error {:.1f} mm at ({:.2f}, {:.2f}) to {:.1f} mm at "
               "({:.2f}, {:.2f}); centre {:.1f} mm\n",
               ctx.configuration(), settings.z, counts.feasible(), records.size(), min_error * 1e3,
               min_at.x(), min_at.y(), max_error * 1e3, max_at.x(), max_at.y(), centre_error * 1e3);
  }
  return summary;
}

}  // namespace cdpr::studies
