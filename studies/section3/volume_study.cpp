#include "studies/section3/volume_study.hpp"

#include <fmt/format.h>
#include <fmt/os.h>
#include <fmt/ostream.h>

#include <cmath>
#include <filesystem>
#include <limits>

#include "core/frame.hpp"
#include "core/workspace.hpp"
#include "studies/output/gnuplot.hpp"
#include "studies/output/paper_comparison.hpp"
#include "studies/output/records_csv.hpp"
#include "studies/paper_values.hpp"

namespace cdpr::studies {

core::GridSpec cell_grid(const core::Vec3& lo, const core::Vec3& hi, double spacing,
                         double* cell_volume) {
  if (!(spacing > 0.0) || !std::isfinite(spacing)) {
    throw std::invalid_argument(fmt::format("volume spacing = {} m must be > 0", spacing));
  }
  core::GridSpec grid;
  for (int k = 0; k < 3; ++k) {
    const double extent = hi[k] - lo[k];
    if (!(extent > 0.0)) {
      throw std::invalid_argument(fmt::format("volume box is empty on axis {}: [{}, {}] m",
                                              "xyz"[k], lo[k], hi[k]));
    }
    grid.n[k] = static_cast<int>(std::ceil(extent / spacing - 1e-9));
    grid.spacing[k] = extent / grid.n[k];
    grid.origin[k] = lo[k] + 0.5 * grid.spacing[k];
  }
  if (cell_volume) *cell_volume = grid.spacing.prod();
  return grid;
}

double limited_volume(const std::vector<PointRecord>& records, double cell_volume, double limit) {
  std::size_t count = 0;
  for (const PointRecord& r : records) count += r.feasible() && r.error <= limit;
  return static_cast<double>(count) * cell_volume;
}

namespace {

std::string limit_key(double limit) { return fmt::format("{:g}", limit); }

}  // namespace

nlohmann::json run_volume_study(const StudyContext& ctx, const VolumeSettings& settings) {
  if (settings.limits.empty()) throw std::invalid_argument("volume study: give at least one --limit");
  for (double limit : settings.limits) {
    if (!(limit >= 0.0) || !std::isfinite(limit)) {
      throw std::invalid_argument(fmt::format("volume --limit = {} m must be >= 0", limit));
    }
  }
  if (!(settings.curve_step > 0.0) || !(settings.curve_max >= 0.0)) {
    throw std::invalid_argument("volume study: the R_V curve needs step > 0 and max >= 0");
  }
  std::filesystem::create_directories(ctx.out_dir);
  const core::Frame frame(ctx.robot);
  const core::Vec3 lo = frame.box_min(), hi = frame.box_max();
  double cell_volume = 0.0;
  const core::GridSpec grid = cell_grid(lo, hi, settings.spacing, &cell_volume);
  const std::vector<PointRecord> records = ctx.evaluate("volume", grid.nodes());
  const double V_T = frame.volume();
  const StatusCounts counts = count_statuses(records);
  const double envelope_cells = static_cast<double>(records.size() - counts.by_status[5]) * cell_volume;

  nlohmann::json summary = {{"study", "volume"},
                            {"configuration", ctx.configuration()},
                            {"V_T", V_T},
                            {"V_T_counted", envelope_cells},
                            {"cell", {grid.spacing.x(), grid.spacing.y(), grid.spacing.z()}},
                            {"cells", {grid.n[0], grid.n[1], grid.n[2]}},
                            {"points", records.size()},
                            {"statuses", status_counts_json(counts)},
                            {"feasible_volume", static_cast<double>(counts.feasible()) * cell_volume}};
  summary["R_V"] = nlohmann::json::object();
  summary["V_L"] = nlohmann::json::object();
  for (double limit : settings.limits) {
    const double V_L = limited_volume(records, cell_volume, limit);
    summary["V_L"][limit_key(limit)] = V_L;
    summary["R_V"][limit_key(limit)] = V_L / V_T;
    // Where V_L lies in height: the lowest and highest cell centres in it.
    double z_lo = std::numeric_limits<double>::infinity(), z_hi = -z_lo;
    for (const PointRecord& r : records) {
      if (r.feasible() && r.error <= limit) z_lo = std::min(z_lo, r.p_des.z()), z_hi = std::max(z_hi, r.p_des.z());
    }
    summary["V_L_z_range"][limit_key(limit)] =
        V_L > 0 ? nlohmann::json::array({z_lo, z_hi}) : nlohmann::json();
    if (const auto paper = paper::fig13_rv(ctx.robot.name, ctx.robot.pulley.joint, limit)) {
      summary["paper"]["R_V"][limit_key(limit)] = beside_paper(V_L / V_T, *paper, "paper Fig. 13");
    }
  }
  {
    auto out = fmt::output_file(ctx.out_dir + "/rv_curve.dat");
    out.print("# limit_m R_V\n");
    summary["R_V_curve"] = nlohmann::json::array();
    const int steps = static_cast<int>(std::floor(settings.curve_max / settings.curve_step + 1e-9));
    for (int i = 0; i <= steps; ++i) {
      const double limit = i * settings.curve_step;
      const double rv = limited_volume(records, cell_volume, limit) / V_T;
      summary["R_V_curve"].push_back({limit, rv});
      out.print("{:.6g} {:.9g}\n", limit, rv);
    }
  }

  if (settings.convergence_check) {
    // A column through the centre, floor to ceiling, which every V_L boundary crosses (the
    // error varies most with height): count it at the study spacing and at half of it; the
    // change says how far the count has converged.
    const core::Vec3& centroid = frame.centre();
    const double half_side = std::min(0.5, 0.1 * std::min(hi.x() - lo.x(), hi.y() - lo.y()));
    const core::Vec3 sub_lo(centroid.x() - half_side, centroid.y() - half_side, lo.z());
    const core::Vec3 sub_hi(centroid.x() + half_side, centroid.y() + half_side, hi.z());
    nlohmann::json check = {{"box", {{"min", {sub_lo.x(), sub_lo.y(), sub_lo.z()}},
                                     {"max", {sub_hi.x(), sub_hi.y(), sub_hi.z()}}}}};
    std::vector<std::vector<PointRecord>> levels;
    std::vector<double> cell_volumes;
    for (double spacing : {settings.spacing, settings.spacing / 2}) {
      double v = 0.0;
      const core::GridSpec sub = cell_grid(sub_lo, sub_hi, spacing, &v);
      levels.push_back(ctx.evaluate(fmt::format("volume_check_{:g}", spacing), sub.nodes()));
      cell_volumes.push_back(v);
    }
    const double box_volume = (sub_hi - sub_lo).prod();
    for (double limit : settings.limits) {
      const double coarse = limited_volume(levels[0], cell_volumes[0], limit) / box_volume;
      const double fine = limited_volume(levels[1], cell_volumes[1], limit) / box_volume;
      check["fraction"][limit_key(limit)] = {{"spacing", coarse}, {"half_spacing", fine},
                                             {"change", fine - coarse}};
    }
    summary["convergence"] = check;
  }
  write_json(ctx.out_dir + "/summary.json", summary);
  if (settings.write_csv) write_records_csv(ctx.out_dir + "/volume.csv", records);

  // Figures: R_V(lim) (Fig. 14) and V_L as a point cloud, every other cell (Fig. 13).
  std::string limit_arrows;
  for (double limit : settings.limits) {
    limit_arrows += fmt::format("set arrow from {0:g}, graph 0 to {0:g}, graph 1 nohead dashtype 2\n", limit);
  }
  write_figure(ctx.out_dir, "rv_curve", fmt::format(R"gp(set title "{} R_V = V_L / V_T (Fig. 14)"
set xlabel "||dp|| limit (m)"
set ylabel "R_V"
set yrange [0:1]
set grid
{}plot "rv_curve.dat" using 1:2 with lines lw 2 title "{}"
)gp", ctx.configuration(), limit_arrows, ctx.configuration()));
  for (double limit : settings.limits) {
    const std::string name = fmt::format("volume_{}", limit_key(limit));
    {
      auto out = fmt::output_file(ctx.out_dir + "/" + name + ".dat");
      out.print("# x y z error_mm: cells in V_L (every other cell on each axis)\n");
      for (int k = 0; k < grid.n[2]; k += 2) {
        for (int j = 0; j < grid.n[1]; j += 2) {
          for (int i = 0; i < grid.n[0]; i += 2) {
            const PointRecord& r = records[grid.index(i, j, k)];
            if (r.feasible() && r.error <= limit) {
              out.print("{:.4g} {:.4g} {:.4g} {:.4g}\n", r.p_des.x(), r.p_des.y(), r.p_des.z(), r.error * 1e3);
            }
          }
        }
      }
    }
    write_figure(ctx.out_dir, name, fmt::format(R"gp(set title "{} V_L for ||dp|| <= {:g} m: R_V = {:.3f} (Fig. 13)"
set xlabel "x (m)"
set ylabel "y (m)"
set zlabel "z (m)"
set xrange [{:g}:{:g}]
set yrange [{:g}:{:g}]
set zrange [{:g}:{:g}]
set view 60, 30
set xyplane at {:g}
set palette rgbformulae 33,13,10
set cblabel "||dp|| (mm)"
splot "{}.dat" using 1:2:3:4 with points pt 7 ps 0.4 lc palette notitle
)gp", ctx.configuration(), limit, limited_volume(records, cell_volume, limit) / V_T, lo.x(), hi.x(),
        lo.y(), hi.y(), lo.z(), hi.z(), lo.z(), name));
  }
  if (ctx.log) {
    std::string rv;
    for (double limit : settings.limits) {
      rv += fmt::format("  R_V({:g}) = {:.3f}", limit, summary["R_V"][limit_key(limit)].get<double>());
    }
    fmt::print(*ctx.log, "{} volume: {} cells of {:.3g} m^3; feasible {:.2f} m^3 of V_T = {:.2f} m^3;{}\n",
               ctx.configuration(), records.size(), cell_volume,
               summary["feasible_volume"].get<double>(), V_T, rv);
  }
  return summary;
}

}  // namespace cdpr::studies
