#include "studies/volume/volume_output.hpp"

#include <fmt/format.h>
#include <fmt/os.h>
#include <fmt/ostream.h>

#include <filesystem>

#include "studies/output/gnuplot.hpp"
#include "studies/output/json_output.hpp"
#include "studies/output/records_csv.hpp"

namespace cdpr::studies {

std::string limit_key(double limit) { return fmt::format("{:g}", limit); }

namespace {

nlohmann::json convergence_json(const VolumeConvergence& c, const std::vector<LimitedVolume>& limits) {
  nlohmann::json check = {{"box", {{"min", vec3_json(c.box_min)}, {"max", vec3_json(c.box_max)}}}};
  for (std::size_t i = 0; i < limits.size(); ++i) {
    const auto& [coarse, fine] = c.fractions[i];
    check["fraction"][limit_key(limits[i].limit)] = {{"spacing", coarse}, {"half_spacing", fine},
                                                     {"change", fine - coarse}};
  }
  return check;
}

// An estimated volume error as a share of V_T; null when it could not be estimated.
nlohmann::json share_of(const std::optional<double>& volume, double V_T) {
  return volume ? nlohmann::json(*volume / V_T) : nlohmann::json();
}

// The rule, the cells it solved and, for the adaptive rule, its estimate of each V_L's error.
nlohmann::json rule_json(const VolumeSummary& s) {
  nlohmann::json rule = {{"name", to_string(s.rule.rule)}, {"cells_solved", s.rule.solved}};
  if (!s.rule.check) return rule;
  const AdaptiveCheck& c = *s.rule.check;
  const double cell_volume = s.cell.prod();
  nlohmann::json estimate = {{"cells_filled", c.filled},
                             {"cells_checked", c.checked},
                             {"status_misplaced", c.status_misplaced},
                             {"max_error_gap", c.max_error_gap}};
  if (!s.orientation_limits.empty()) estimate["max_orientation_gap"] = c.max_orientation_gap;
  std::size_t i = 0;
  for (const LimitedVolume& v : s.limits) estimate["R_V_error"][limit_key(v.limit)] = share_of(c.volume_error(i++, cell_volume), s.V_T);
  for (const LimitedVolume& v : s.orientation_limits) {
    estimate["orientation_R_V_error"][limit_key(v.limit)] = share_of(c.volume_error(i++, cell_volume), s.V_T);
  }
  std::optional<double> curve_error = 0.0;  // the largest over the curve's limits
  for (; i < c.misplaced.size() && curve_error; ++i) {
    const std::optional<double> e = c.volume_error(i, cell_volume);
    curve_error = e ? std::optional<double>(std::max(*curve_error, *e)) : std::nullopt;
  }
  estimate["R_V_curve_max_error"] = share_of(curve_error, s.V_T);
  rule["estimate"] = estimate;
  return rule;
}

}  // namespace

nlohmann::json volume_summary_json(const VolumeSummary& s) {
  nlohmann::json out = {{"study", "volume"},
                        {"configuration", s.configuration},
                        {"V_T", s.V_T},
                        {"V_T_counted", s.V_T_counted},
                        {"cell", vec3_json(s.cell)},
                        {"cells", s.cells},
                        {"points", s.counts.total()},
                        {"statuses", status_counts_json(s.counts)},
                        {"feasible_volume", s.feasible_volume},
                        {"rule", rule_json(s)}};
  out["R_V"] = nlohmann::json::object();
  out["V_L"] = nlohmann::json::object();
  for (const LimitedVolume& v : s.limits) {
    out["V_L"][limit_key(v.limit)] = v.V_L;
    out["R_V"][limit_key(v.limit)] = v.R_V;
    out["V_L_z_range"][limit_key(v.limit)] =
        v.z_range ? nlohmann::json::array({v.z_range->first, v.z_range->second}) : nlohmann::json();
  }
  out["R_V_curve"] = nlohmann::json::array();
  for (const auto& [limit, rv] : s.curve) out["R_V_curve"].push_back({limit, rv});
  if (s.convergence) out["convergence"] = convergence_json(*s.convergence, s.limits);
  for (const LimitedVolume& v : s.orientation_limits) {  // a rigid platform's, when asked for
    out["orientation_V_L"][limit_key(v.limit)] = v.V_L;
    out["orientation_R_V"][limit_key(v.limit)] = v.R_V;
  }
  for (const auto& [limit, rv] : s.orientation_curve) out["orientation_R_V_curve"].push_back({limit, rv});
  return out;
}

namespace {

void write_curve_data(const std::string& path, const std::vector<std::pair<double, double>>& curve, const char* unit) {
  auto out = fmt::output_file(path);
  out.print("# limit_{} R_V\n", unit);
  for (const auto& [limit, rv] : curve) out.print("{:.6g} {:.9g}\n", limit, rv);
}

// V_L as a point cloud, every other cell on each axis.
void write_cloud_data(const std::string& path, const VolumeResult& result, double limit) {
  const core::GridSpec& grid = result.field.grid;
  auto out = fmt::output_file(path);
  out.print("# x y z error_mm: cells in V_L (every other cell on each axis)\n");
  for (int k = 0; k < grid.n[2]; k += 2) {
    for (int j = 0; j < grid.n[1]; j += 2) {
      for (int i = 0; i < grid.n[0]; i += 2) {
        const CellValue& v = result.field.values[grid.index(i, j, k)];
        if (v.feasible() && v.error <= limit) {
          const core::Vec3 p = grid.node(i, j, k);
          out.print("{:.4g} {:.4g} {:.4g} {:.4g}\n", p.x(), p.y(), p.z(), v.error * 1e3);
        }
      }
    }
  }
}

void plot_curve(const std::string& dir, const VolumeSummary& s) {
  std::string limit_arrows;
  for (const LimitedVolume& v : s.limits) {
    limit_arrows += fmt::format("set arrow from {0:g}, graph 0 to {0:g}, graph 1 nohead dashtype 2\n", v.limit);
  }
  write_figure(dir, "rv_curve", fmt::format(R"gp(set title "{} R_V = V_L / V_T (Fig. 14)"
set xlabel "||dp|| limit (m)"
set ylabel "R_V = V_L / V_T (dimensionless)"
set yrange [0:1]
set grid
{}plot "rv_curve.dat" using 1:2 with lines lw 2 title "{}"
)gp", s.configuration, limit_arrows, s.configuration));
}

void plot_orientation_curve(const std::string& dir, const VolumeSummary& s) {
  std::string limit_arrows;
  for (const LimitedVolume& v : s.orientation_limits) {
    limit_arrows += fmt::format("set arrow from {0:g}, graph 0 to {0:g}, graph 1 nohead dashtype 2\n", v.limit * 1e3);
  }
  write_figure(dir, "rv_orientation_curve", fmt::format(R"gp(set title "{} R_V of the orientation error"
set xlabel "orientation error limit (mrad)"
set ylabel "R_V = V_L / V_T (dimensionless)"
set yrange [0:1]
set grid
{}plot "rv_orientation_curve.dat" using ($1*1e3):2 with lines lw 2 title "{}"
)gp", s.configuration, limit_arrows, s.configuration));
}

void plot_cloud(const std::string& dir, const VolumeResult& result, const LimitedVolume& v) {
  const std::string name = fmt::format("volume_{}", limit_key(v.limit));
  write_cloud_data(dir + "/" + name + ".dat", result, v.limit);
  const core::GridSpec& grid = result.field.grid;
  const core::Vec3 lo = grid.origin - 0.5 * grid.spacing;
  const core::Vec3 hi = lo + grid.spacing.cwiseProduct(core::Vec3(grid.n[0], grid.n[1], grid.n[2]));
  write_figure(dir, name, fmt::format(R"gp(set title "{} V_L for ||dp|| <= {:g} m: R_V = {:.3f} (Fig. 13)"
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
)gp", result.summary.configuration, v.limit, v.R_V, lo.x(), hi.x(), lo.y(), hi.y(), lo.z(), hi.z(), lo.z(), name));
}

}  // namespace

void write_volume(const StudyContext& ctx, const VolumeResult& result, const nlohmann::json& summary,
                  bool write_csv) {
  std::filesystem::create_directories(ctx.out_dir);
  const VolumeSummary& s = result.summary;
  ctx.timed(s.configuration + " volume files (summary.json, rv_curve.dat, volume.csv)", [&] {
    write_curve_data(ctx.out_dir + "/rv_curve.dat", s.curve, "m");
    write_summary_json(ctx.out_dir, summary);
    if (write_csv) write_records_csv(ctx.out_dir + "/volume.csv", result.field.records);
    if (!s.orientation_curve.empty()) write_curve_data(ctx.out_dir + "/rv_orientation_curve.dat", s.orientation_curve, "rad");
  });
  ctx.timed(s.configuration + " volume figures (data and scripts)", [&] {
    plot_curve(ctx.out_dir, s);
    if (!s.orientation_curve.empty()) plot_orientation_curve(ctx.out_dir, s);
    for (const LimitedVolume& v : s.limits) plot_cloud(ctx.out_dir, result, v);
  });
  if (ctx.log) {
    std::string rv;
    for (const LimitedVolume& v : s.limits) rv += fmt::format("  R_V({:g}) = {:.3f}", v.limit, v.R_V);
    fmt::print(*ctx.log, "{} volume: {} cells of {:.3g} m^3 ({} solved, {} rule); feasible {:.2f} m^3 of V_T = {:.2f} m^3;{}\n",
               s.configuration, result.field.values.size(), s.cell.prod(), s.rule.solved, to_string(s.rule.rule),
               s.feasible_volume, s.V_T, rv);
  }
}

}  // namespace cdpr::studies
