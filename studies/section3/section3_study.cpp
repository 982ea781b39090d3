#include "studies/section3/section3_study.hpp"

#include <fmt/format.h>
#include <fmt/ranges.h>
#include <fmt/os.h>
#include <fmt/ostream.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "studies/output/gnuplot.hpp"
#include "studies/output/paper_comparison.hpp"

namespace cdpr::studies {

namespace {

double top_view_distance(const core::Vec3& a, double x, double y) { return std::hypot(a.x() - x, a.y() - y); }

struct PlaneNode {
  double x = 0.0, y = 0.0, error = 0.0;
  bool feasible = false;
};

// The nodes of a plane study's CSV (written by write_records_csv), in grid order.
std::vector<PlaneNode> read_plane_nodes(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error("cannot read " + path);
  std::vector<PlaneNode> nodes;
  std::string line;
  std::getline(in, line);  // header: x_des,y_des,z_des,x,y,z,error,set,t1,t2,t3,status,...
  while (std::getline(in, line)) {
    std::vector<std::string> cells;
    std::stringstream row(line);
    for (std::string cell; std::getline(row, cell, ',');) cells.push_back(cell);
    if (cells.size() < 12) throw std::runtime_error("malformed row in " + path + ": " + line);
    nodes.push_back({std::stod(cells[0]), std::stod(cells[1]), std::stod(cells[6]), cells[11] == "converged"});
  }
  return nodes;
}

}  // namespace

nlohmann::json run_section3_study(const StudyContext& base, const Section3Settings& settings) {
  nlohmann::json summary = {{"study", "section3"}, {"configurations", nlohmann::json::object()}};
  nlohmann::json checks = nlohmann::json::array();
  std::filesystem::create_directories(base.out_dir);
  std::vector<std::string> names;
  for (const char* preset : {"cdpr3", "cdpr4"}) {
    for (core::Joint joint : {core::Joint::kSR, core::Joint::kDR}) {
      StudyContext ctx = base;
      const core::Robot overrides = base.robot;
      ctx.robot = core::preset_robot(preset);
      ctx.robot.pulley = overrides.pulley;
      ctx.robot.pulley.joint = joint;
      if (ctx.robot.pulley.radius == 0.0) ctx.robot.pulley = core::PulleyDesign{joint};
      ctx.robot.cable = overrides.cable;
      ctx.robot.platform_mass = overrides.platform_mass;
      ctx.robot.gravity = overrides.gravity;
      core::validate(ctx.robot);
      const std::string name = ctx.configuration();
      names.push_back(name);
      nlohmann::json entry;
      // Each sub-study is a stage: a resumed run skips the finished ones.
      ctx.out_dir = base.out_dir + "/" + name + "/path";
      entry["path"] = ctx.stage(name + "/path", fmt::format("path spacing {}", settings.path.spacing),
                                [&] { return run_path_study(ctx, settings.path); });
      ctx.out_dir = base.out_dir + "/" + name + "/plane";
      entry["plane"] = ctx.stage(name + "/plane", fmt::format("plane z {} n {}", settings.plane.z, settings.plane.n),
                                 [&] { return run_plane_study(ctx, settings.plane); });
      ctx.out_dir = base.out_dir + "/" + name + "/volume";
      entry["volume"] = ctx.stage(
          name + "/volume",
          fmt::format("volume cell {} limits {} check {} curve {} {} csv {}", settings.volume.spacing,
                      fmt::join(settings.volume.limits, ","), settings.volume.convergence_check,
                      settings.volume.curve_max, settings.volume.curve_step, settings.volume.write_csv),
          [&] { return run_volume_study(ctx, settings.volume); });
      summary["configurations"][name] = entry;

      // The orderings of Fig. 12 (plane z = 2.5 m).
      const nlohmann::json& plane = entry["plane"];
      if (plane["min_error"].is_null()) continue;
      const double min_x = plane["min_at"][0], min_y = plane["min_at"][1];
      const double max_x = plane["max_at"][0], max_y = plane["max_at"][1];
      double min_to_corner = 1e9, max_to_corner = 1e9;
      for (const core::Vec3& a : ctx.robot.pulleys) {
        min_to_corner = std::min(min_to_corner, top_view_distance(a, min_x, min_y));
        max_to_corner = std::min(max_to_corner, top_view_distance(a, max_x, max_y));
      }
      const double min_to_centre = std::hypot(min_x, min_y), max_to_centre = std::hypot(max_x, max_y);
      if (plane["corner_error"].is_null() || plane["centre_error"].is_null()) {
        checks.push_back(paper_check(name + ": orderings of Fig. 12", false,
                               "not evaluated: no feasible node near the centre or within 0.75 m of a corner"));
        continue;
      }
      const double centre = plane["centre_error"], corner = plane["corner_error"];
      if (joint == core::Joint::kSR) {
        checks.push_back(paper_check(name + ": smallest error at the centre, largest towards the corners",
                               min_to_centre < 1.0 && max_to_corner < max_to_centre && corner > centre,
                               fmt::format("min {:.1f} mm at {:.2f} m from the centre; max {:.1f} mm at "
                                           "{:.2f} m from a corner; centre {:.1f} mm, corners {:.1f} mm",
                                           plane["min_error"].get<double>() * 1e3, min_to_centre,
                                           plane["max_error"].get<double>() * 1e3, max_to_corner,
                                           centre * 1e3, corner * 1e3)));
      } else if (std::string(preset) == "cdpr4") {
        checks.push_back(paper_check(name + ": largest error at the centre, smallest towards the corners",
                               max_to_centre < 1.0 && min_to_corner < min_to_centre && corner < centre,
                               fmt::format("max {:.1f} mm at {:.2f} m from the centre; min {:.1f} mm at "
                                           "{:.2f} m from a corner; centre {:.1f} mm, corners {:.1f} mm",
                                           plane["max_error"].get<double>() * 1e3, max_to_centre,
                                           plane["min_error"].get<double>() * 1e3, min_to_corner,
                                           centre * 1e3, corner * 1e3)));
      }
    }
  }
  for (const char* preset : {"cdpr3", "cdpr4"}) {
    const nlohmann::json& sr = summary["configurations"][std::string(preset) + "_sr"];
    const nlohmann::json& dr = summary["configurations"][std::string(preset) + "_dr"];
    if (sr["plane"]["max_error"].is_null() || dr["plane"]["max_error"].is_null()) continue;
    const double sr_min = sr["plane"]["min_error"], dr_max = dr["plane"]["max_error"];
    checks.push_back(paper_check(std::string(preset) + ": the largest DR error below the smallest SR error over the plane",
                           dr_max < sr_min,
                           fmt::format("DR max {:.1f} mm vs SR min {:.1f} mm", dr_max * 1e3, sr_min * 1e3)));
    // Node by node on the same grid (the planes' CSVs): where is DR above SR?
    const std::vector<PlaneNode> sr_nodes = read_plane_nodes(base.out_dir + "/" + preset + "_sr/plane/plane.csv");
    const std::vector<PlaneNode> dr_nodes = read_plane_nodes(base.out_dir + "/" + preset + "_dr/plane/plane.csv");
    std::size_t both = 0, dr_above = 0;
    double farthest = 0.0;
    for (std::size_t i = 0; i < std::min(sr_nodes.size(), dr_nodes.size()); ++i) {
      if (!sr_nodes[i].feasible || !dr_nodes[i].feasible) continue;
      ++both;
      if (dr_nodes[i].error > sr_nodes[i].error) {
        ++dr_above;
        farthest = std::max(farthest, std::hypot(sr_nodes[i].x, sr_nodes[i].y));
      }
    }
    summary["plane_comparison"][preset] = {{"nodes_feasible_in_both", both}, {"nodes_dr_above_sr", dr_above},
                                           {"farthest_dr_above_sr_from_origin", farthest}};
    checks.push_back(paper_check(std::string(preset) + ": DR error below SR error at every node of the plane", dr_above == 0,
                           dr_above == 0 ? fmt::format("DR below SR on all {} nodes", both)
                                         : fmt::format("DR above SR on {} of {} nodes, all within {:.2f} m of the centre",
                                                       dr_above, both, farthest)));
    for (const auto& [limit, rv_sr] : sr["volume"]["R_V"].items()) {
      const double rv_dr = dr["volume"]["R_V"][limit];
      checks.push_back(paper_check(fmt::format("{}: R_V({}) of DR above SR", preset, limit),
                             rv_dr > rv_sr.get<double>(),
                             fmt::format("DR {:.3f} vs SR {:.3f}", rv_dr, rv_sr.get<double>())));
    }
  }
  summary["checks"] = checks;
  write_json(base.out_dir + "/summary.json", summary);

  // Fig. 10, 11 and 14 side by side for the four configurations.
  std::string path_plots, rv_plots;
  {
    auto out = fmt::output_file(base.out_dir + "/path_min_max.dat");
    out.print("# configuration min_error_mm max_error_mm\n");
    for (const std::string& name : names) {
      const nlohmann::json& path = summary["configurations"][name]["path"];
      path_plots += fmt::format("{}\"{}/path/path.csv\" using 1:(stringcolumn(13) eq \"converged\" ? $8*1000 : NaN) with lines lw 2 title \"{}\"",
                                path_plots.empty() ? "" : ", \\\n     ", name, name);
      rv_plots += fmt::format("{}\"{}/volume/rv_curve.dat\" using 1:2 with lines lw 2 title \"{}\"",
                              rv_plots.empty() ? "" : ", \\\n     ", name, name);
      out.print("{} {:.6g} {:.6g}\n", name, path["min_error"].is_null() ? NAN : path["min_error"].get<double>() * 1e3,
                path["max_error"].is_null() ? NAN : path["max_error"].get<double>() * 1e3);
    }
  }
  write_figure(base.out_dir, "fig10_path_errors", fmt::format(R"gp(set title "Position error along the paths (Fig. 10)"
set xlabel "s along the path (m)"
set ylabel "||dp|| (mm)"
set grid
set datafile separator ","
plot {}
)gp", path_plots));
  write_figure(base.out_dir, "fig11_path_min_max", R"gp(set title "Minimum and maximum of ||dp|| along the paths (Fig. 11)"
set style data histogram
set style histogram cluster gap 1
set style fill solid 0.8 border -1
set ylabel "||dp|| (mm)"
set grid ytics
plot "path_min_max.dat" using 2:xtic(1) title "min", "" using 3 title "max"
)gp");
  write_figure(base.out_dir, "fig14_rv_curves", fmt::format(R"gp(set title "R_V as a function of the error limit (Fig. 14)"
set xlabel "||dp|| limit (m)"
set ylabel "R_V"
set yrange [0:1]
set grid
set key bottom right
plot {}
)gp", rv_plots));
  if (base.log) {
    for (const auto& c : checks) {
      fmt::print(*base.log, "[{}] {}: {}\n", c["holds"].get<bool>() ? "holds" : "DOES NOT HOLD",
                 c["check"].get<std::string>(), c["detail"].get<std::string>());
    }
  }
  return summary;
}

}  // namespace cdpr::studies
