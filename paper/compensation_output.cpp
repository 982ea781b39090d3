// `cdpr study compensation`'s report and figures (paper/compensation_study.hpp).
#include <fmt/format.h>
#include <fmt/os.h>

#include <algorithm>
#include <cctype>
#include <cmath>

#include "paper/compensation_study.hpp"
#include "studies/output/gnuplot.hpp"

namespace cdpr::paper {

namespace {

std::string mm(double metres) { return std::isfinite(metres) ? fmt::format("{:.3f}", 1e3 * metres) : "n/a"; }

// The pairs a mean leaves out, when there are some.
std::string left_out(const studies::CompensatedErrors& e) {
  return e.failures ? fmt::format(" ({} of {} left out)", e.failures, e.pairs) : "";
}

std::string lower(std::string text) {
  std::transform(text.begin(), text.end(), text.begin(), [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return text;
}

std::string robot_markdown(const CompensationRobot& r, const std::string& region) {
  std::string md = fmt::format("## {}\n\nOver {} ({:.2f} m³, grid), strict {}; the controller takes E = {:.1f} GPa, the "
                               "truth's band [{:.1f}, {:.1f}] GPa. Errors in mm.\n\n",
                               r.robot, region, r.region.volume(), r.strict ? "on" : "off", r.e_model * 1e-9, r.e_min * 1e-9,
                               r.e_max * 1e-9);
  md += "| design | joint, h, r_p (mm) | standard | compensated, exact | table | E band: mean | E_min | E_max | designed "
        "calibration |\n";
  md += "|---|---|---|---|---|---|---|---|---|\n";
  for (const CompensationCase& c : r.cases) {
    md += fmt::format("| {} | {}, {:.1f}, {:.1f} | {}{} | {}{} | {}{} | {}{} | {} | {} | {}{} |\n", c.label,
                      core::to_string(c.pulley.joint), 1e3 * c.pulley.lever_arm, 1e3 * c.pulley.radius, mm(c.standard),
                      c.standard_infeasible ? fmt::format(" ({} infeasible)", c.standard_infeasible) : "", mm(c.exact.mean_error),
                      left_out(c.exact), mm(c.table.mean_error), left_out(c.table), mm(c.band.mean_error), left_out(c.band),
                      mm(c.e_min.mean_error), mm(c.e_max.mean_error), mm(c.calibrated.mean_error), left_out(c.calibrated));
  }
  if (!r.cases.empty()) {
    const CompensationCase& best = r.cases[r.best_under_band];
    md += fmt::format("\nSmallest index under the E band: **{}** ({} mm). Table spacing {:.3g} m.\n", best.label,
                      mm(best.band.mean_error), r.cases.front().table_spacing);
  }
  return md + fmt::format("\n![indices, {0}](indices_{1}.png)\n\n", r.robot, lower(r.robot));
}

void write_robot_figure(const std::string& dir, const CompensationRobot& r) {
  const std::string name = "indices_" + lower(r.robot);
  {
    auto out = fmt::output_file(dir + "/" + name + ".dat");
    out.print("# case label standard_mm table_mm band_mean_mm e_min_mm e_max_mm\n");
    for (std::size_t k = 0; k < r.cases.size(); ++k) {
      const CompensationCase& c = r.cases[k];
      out.print("{} \"{}\" {:.6g} {:.6g} {:.6g} {:.6g} {:.6g}\n", k, c.label, 1e3 * c.standard, 1e3 * c.table.mean_error,
                1e3 * c.band.mean_error, 1e3 * c.e_min.mean_error, 1e3 * c.e_max.mean_error);
    }
  }
  const std::string plot = fmt::format(R"gp(set title "{0}: standard controller against compensation"
set xrange [-0.5:{1}]
set logscale y
set ylabel "global index (mm)"
set xtics rotate by -30
set grid ytics
plot "{2}.dat" using 1:3:xtic(2) with points pt 7 ps 1.5 title "standard", \
     "" using 1:6 with points pt 11 ps 1.3 title "compensated, truth E = E_min", \
     "" using 1:7 with points pt 9 ps 1.3 title "compensated, truth E = E_max", \
     "" using 1:5 with points pt 5 ps 1.3 title "compensated, truth E uniform in the band (mean)", \
     "" using 1:4 with points pt 13 ps 1.5 title "compensated with the table (E right)"
)gp", r.robot, static_cast<double>(r.cases.size()) - 0.5, name);
  studies::write_figure(dir, name, plot);
}

}  // namespace

std::string compensation_report_markdown(const CompensationStudyResult& r) {
  std::string md =
      "# Compensation: the standard controller against compensated lengths\n\nThe global index of the paper's standard "
      "controller and of a controller that commands the compensated lengths (docs/compensation.md): with the exact model, "
      "with a correction table (trilinear), and with E unknown in a band (the band's mean over a Latin hypercube of E, and "
      "at each end). Left out of a mean: the nodes with no compensated command or whose equilibrium is not feasible; for "
      "the table also the nodes in a cell whose corners command different sets (a controller switching sets does not "
      "interpolate across the switch).\n\n";
  md += robot_markdown(r.cdpr4, "RW_C of the paper study's full run");
  md += robot_markdown(r.cogiro, "the common feasible box of its plan (docs/six_dof.md)");
  return md + "Not computed yet: the uncertainty of a 30-pose designed calibration (waits for the calibration issue).\n";
}

void write_compensation_figures(const std::string& dir, const CompensationStudyResult& r) {
  write_robot_figure(dir, r.cdpr4);
  write_robot_figure(dir, r.cogiro);
}

}  // namespace cdpr::paper
