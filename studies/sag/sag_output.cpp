#include <fmt/format.h>
#include <fmt/os.h>

#include <cmath>

#include "studies/output/gnuplot.hpp"
#include "studies/output/json_output.hpp"
#include "studies/sag/sag_study.hpp"

namespace cdpr::studies {

namespace {

nlohmann::json case_json(const SagSettings& s, const SagCase& c) {
  nlohmann::json beyond = nlohmann::json::array();
  for (std::size_t l = 0; l < s.limits.size(); ++l) {
    beyond.push_back({{"limit", s.limits[l]},
                      {"nodes", c.beyond[l]},
                      {"fraction", c.both_feasible ? static_cast<double>(c.beyond[l]) / static_cast<double>(c.both_feasible) : 0.0}});
  }
  return {{"robot", c.label},
          {"joint", core::to_string(c.robot.pulley.joint)},
          {"linear_mass", c.robot.cable.linear_mass},
          {"cable_diameter", c.robot.cable.diameter},
          {"plane_z", c.plane_z},
          {"nodes", c.straight.size()},
          {"feasible_in_both", c.both_feasible},
          {"median_displacement", c.median_displacement},
          {"max_displacement", c.max_displacement},
          {"moved_beyond", beyond},
          {"mean_error_straight", number_or_null(c.mean_straight)},
          {"mean_error_catenary", number_or_null(c.mean_catenary)},
          {"max_orientation_error_change", c.max_orientation_change}};
}

// Whether DR's mean error is below SR's on the same robot, for each cable model.
nlohmann::json joint_comparisons(const SagResult& r) {
  nlohmann::json out = nlohmann::json::array();
  for (const SagCase& sr : r.cases) {
    if (sr.robot.pulley.joint != core::Joint::kSR) continue;
    for (const SagCase& dr : r.cases) {
      if (dr.robot.pulley.joint != core::Joint::kDR || dr.robot.name != sr.robot.name ||
          dr.robot.pulleys != sr.robot.pulleys) {
        continue;
      }
      out.push_back({{"robot", sr.robot.name},
                     {"straight", {{"SR", sr.mean_straight}, {"DR", dr.mean_straight}, {"DR_beats_SR", dr.mean_straight < sr.mean_straight}}},
                     {"catenary", {{"SR", sr.mean_catenary}, {"DR", dr.mean_catenary}, {"DR_beats_SR", dr.mean_catenary < sr.mean_catenary}}}});
    }
  }
  return out;
}

}  // namespace

nlohmann::json sag_summary_json(const SagResult& r) {
  nlohmann::json cases = nlohmann::json::array();
  for (const SagCase& c : r.cases) cases.push_back(case_json(r.settings, c));
  return {{"study", "sag"},
          {"plane_nodes_per_side", r.settings.n},
          {"cases", cases},
          {"sr_against_dr", joint_comparisons(r)},
          {"note", "each plane solved with straight cables and with catenaries (cable.linear_mass, steel rope: "
                   "0.634 x 7850 kg/m^3 x the cross-section); displacement |p_catenary - p_straight| where both are "
                   "feasible; errors and displacements in m, angles in rad"}};
}

std::string sag_report_markdown(const SagResult& r) {
  std::string md = "# Where cable sag matters\n\nEach robot's plane of desired poses (its mid-height) solved with straight "
                   "cables and with elastic catenaries under the cable's weight (docs/sag.md). Displacement: how far the "
                   "weight moves the platform, where both models are feasible.\n\n";
  md += "| robot | cable (mm, kg/m) | z (m) | nodes in both | median / largest move (mm) | > 1 mm | > 5 mm | mean error straight / catenary (mm) |\n";
  md += "|---|---|---|---|---|---|---|---|\n";
  for (const SagCase& c : r.cases) {
    const auto share = [&](std::size_t l) {
      return l < c.beyond.size() && c.both_feasible ? fmt::format("{:.1f} %", 100.0 * static_cast<double>(c.beyond[l]) / static_cast<double>(c.both_feasible)) : std::string("-");
    };
    md += fmt::format("| {} | {:g}, {:.4f} | {:.3f} | {} | {:.3f} / {:.3f} | {} | {} | {:.2f} / {:.2f} |\n", c.label,
                      1e3 * c.robot.cable.diameter, c.robot.cable.linear_mass, c.plane_z, c.both_feasible,
                      1e3 * c.median_displacement, 1e3 * c.max_displacement, share(0), share(1), 1e3 * c.mean_straight,
                      1e3 * c.mean_catenary);
  }
  md += "\n";
  for (const nlohmann::json& j : joint_comparisons(r)) {
    md += fmt::format("- {}: DR {} SR with straight cables ({:.2f} against {:.2f} mm), {} with catenaries ({:.2f} against {:.2f} mm).\n",
                      j["robot"].get<std::string>(), j["straight"]["DR_beats_SR"].get<bool>() ? "beats" : "does not beat",
                      1e3 * j["straight"]["DR"].get<double>(), 1e3 * j["straight"]["SR"].get<double>(),
                      j["catenary"]["DR_beats_SR"].get<bool>() ? "beats it" : "does not beat it",
                      1e3 * j["catenary"]["DR"].get<double>(), 1e3 * j["catenary"]["SR"].get<double>());
  }
  md += "\n";
  for (std::size_t k = 0; k < r.cases.size(); ++k) md += fmt::format("![{0}](sag_{1}.png) ", r.cases[k].label, k + 1);
  return md + "\n";
}

namespace {

void write_case(const std::string& dir, const SagCase& c, int k) {
  const std::string name = fmt::format("sag_{}", k);
  auto csv = fmt::output_file(dir + "/" + name + ".csv");
  csv.print("x,y,z,status_straight,status_catenary,error_straight,error_catenary,displacement\n");
  auto dat = fmt::output_file(dir + "/" + name + ".dat");
  dat.print("# x y displacement_mm (NaN: not feasible in both models), rows of constant y\n");
  for (int j = 0; j < c.grid.n[1]; ++j) {
    for (int i = 0; i < c.grid.n[0]; ++i) {
      const std::size_t n = c.grid.index(i, j, 0);
      const core::Vec3 p = c.grid.node(i, j, 0);
      const PointRecord &a = c.straight[n], &b = c.catenary[n];
      csv.print("{:.6g},{:.6g},{:.6g},{},{},{:.9g},{:.9g},{:.9g}\n", p.x(), p.y(), p.z(), to_string(a.status), to_string(b.status),
                a.error, b.error, c.displacement[n]);
      const double moved = c.displacement[n];
      dat.print("{:.6g} {:.6g} {}\n", p.x(), p.y(), std::isnan(moved) ? std::string("NaN") : fmt::format("{:.6g}", 1e3 * moved));
    }
    dat.print("\n");
  }
  dat.close();  // gnuplot reads it, on the figure thread
  write_figure(dir, name, fmt::format(R"gp(set title {}
set size ratio -1
set xlabel "x (m)"
set ylabel "y (m)"
set cblabel "platform moved by the cables' weight (mm)"
set palette rgb 21,22,23
set logscale cb
set cbrange [1e-3:*]
set view map
set pm3d map corners2color c1
splot "{}.dat" using 1:2:3 with pm3d notitle
)gp", gnuplot_quote(fmt::format("{}: sag moves the platform, z = {:.2f} m ({:.4f} kg/m)", c.label, c.plane_z,
                                                                      c.robot.cable.linear_mass)), name));
}

}  // namespace

void write_sag_outputs(const std::string& dir, const SagResult& r) {
  for (std::size_t k = 0; k < r.cases.size(); ++k) write_case(dir, r.cases[k], static_cast<int>(k) + 1);
}

}  // namespace cdpr::studies
