// `cdpr study robots`'s files: summary.json, robots.csv, report.md and the figure of the
// position index per robot and joint.
#include <fmt/format.h>
#include <fmt/os.h>

#include <cmath>
#include <filesystem>

#include "core/robot/frame.hpp"
#include "paper/robots_study.hpp"
#include "studies/output/gnuplot.hpp"
#include "studies/output/json_output.hpp"

namespace cdpr::paper {

namespace {

const JointIndices* of(const RobotRow& row, core::Joint joint) {
  for (const JointIndices& j : row.joints) {
    if (j.joint == joint) return &j;
  }
  return nullptr;
}


std::string kind(const RobotRow& row) {
  return fmt::format("{}, {}", row.fully_constrained ? "fully constrained" : "suspended",
                     row.studied.robot.rigid_platform() ? "rigid platform" : "point mass");
}

// The mean position errors of SR and DR over the nodes both hold, and how many there are.
struct CommonNodes {
  double sr = 0.0, dr = 0.0;
  std::size_t nodes = 0;
};

CommonNodes common_nodes(const JointIndices& sr, const JointIndices& dr) {
  CommonNodes c;
  for (std::size_t n = 0; n < sr.node_errors.size() && n < dr.node_errors.size(); ++n) {
    if (std::isnan(sr.node_errors[n]) || std::isnan(dr.node_errors[n])) continue;
    c.sr += sr.node_errors[n];
    c.dr += dr.node_errors[n];
    ++c.nodes;
  }
  return c;
}

// "yes", "no" or "-": whether DR's mean position error is below SR's over the nodes both hold.
std::string dr_beats_sr(const RobotRow& row) {
  const JointIndices *sr = of(row, core::Joint::kSR), *dr = of(row, core::Joint::kDR);
  if (!sr || !dr) return "-";
  const CommonNodes c = common_nodes(*sr, *dr);
  if (c.nodes == 0) return "-";
  return fmt::format("{} ({} nodes)", c.dr < c.sr ? "yes" : "no", c.nodes);
}

nlohmann::json joint_json(const JointIndices& j) {
  return {{"joint", core::to_string(j.joint)},
          {"position_index", studies::number_or_null(j.position_index)},
          {"orientation_index", studies::number_or_null(j.orientation_index)},
          {"held_nodes", j.held},
          {"nodes", j.nodes},
          {"statuses", studies::status_counts_json(j.counts)},
          {"within_tension_limits_percent", studies::number_or_null(j.within_limits_percent())}};
}

nlohmann::json row_json(const RobotRow& row) {
  nlohmann::json joints = nlohmann::json::array();
  for (const JointIndices& j : row.joints) joints.push_back(joint_json(j));
  const core::Robot& r = row.studied.robot;
  if (!row.studied.refused.empty()) {
    return {{"robot", row.studied.name}, {"source", row.studied.source}, {"diagnosis", row.diagnosis}};
  }
  return {{"robot", row.studied.name}, {"source", row.studied.source}, {"cables", r.cable_count()},
          {"mass", r.platform_mass}, {"kind", kind(row)}, {"controller", core::to_string(row.controller)},
          {"tension_limits", {r.cable.min_tension, r.cable.max_tension}},
          {"rw_max", studies::box_json(row.rw_max)}, {"rw_max_statuses", studies::status_counts_json(row.rw_counts)},
          {"joints", joints}, {"dr_beats_sr", dr_beats_sr(row)}, {"diagnosis", row.diagnosis}};
}

std::string mm(double m) { return std::isfinite(m) ? fmt::format("{:.2f}", 1e3 * m) : "-"; }
std::string percent(double p) { return std::isfinite(p) ? fmt::format("{:.0f}", p) : "-"; }

void write_csv(const std::string& dir, const std::vector<RobotRow>& rows) {
  auto out = fmt::output_file(dir + "/robots.csv");
  out.print("robot,cables,kind,controller,rw_max_volume_m3,joint,position_index_m,orientation_index_rad,held_nodes,nodes,"
            "within_tension_limits_percent\n");
  for (const RobotRow& row : rows) {
    if (!row.studied.refused.empty()) continue;
    const double volume = row.rw_max ? row.rw_max->volume() : 0.0;
    if (row.joints.empty()) {
      out.print("{},{},{},{},{},,,,,,\n", row.studied.name, row.studied.robot.cable_count(), kind(row),
                core::to_string(row.controller), volume);
    }
    for (const JointIndices& j : row.joints) {
      out.print("{},{},{},{},{},{},{},{},{},{},{}\n", row.studied.name, row.studied.robot.cable_count(), kind(row),
                core::to_string(row.controller), volume, core::to_string(j.joint), j.position_index, j.orientation_index,
                j.held, j.nodes, j.within_limits_percent());
    }
  }
}

void write_report(const std::string& dir, const std::vector<RobotRow>& rows, const RobotsSettings& s, bool figure) {
  auto out = fmt::output_file(dir + "/report.md");
  out.print("# The paper's question on the field's robots\n\n"
            "Each robot's RW_max is the standard model's (no pulleys, {} nodes along the frame's longest side), under the "
            "controller that fits it: standard where it hangs below its pulleys, pretensioned (tensions planned in "
            "[{:g} N, T_a]) where it is fully constrained. Over a grid of it (N = {}), the mean position and orientation "
            "errors with no pulleys (the cables' elasticity alone) and with the paper's SR and DR pulleys (h = {:g} mm, "
            "r_p = {:g} mm), over every node where the solver finds the equilibrium near the desired pose, within the "
            "tension limits or not (statuses converged, over_tension, slack); the \"within\" columns give the share of the "
            "nodes whose equilibrium keeps every tension within the robot's limits; \"DR beats SR\" compares the two "
            "over the nodes both hold.\n\n",
            s.rw_nodes, s.min_tension, s.index_points, 1e3 * s.lever_arm, 1e3 * s.radius);
  out.print("| robot | cables | kind | controller | RW_max m³ | none mm | SR mm | DR mm | SR mrad | DR mrad | SR within % | "
            "DR within % | DR beats SR |\n|---|---|---|---|---|---|---|---|---|---|---|---|---|\n");
  for (const RobotRow& row : rows) {
    if (!row.studied.refused.empty()) {
      out.print("| {} | | not imported | | | | | | | | | | |\n", row.studied.name);
      continue;
    }
    const JointIndices *none = of(row, core::Joint::kNone), *sr = of(row, core::Joint::kSR), *dr = of(row, core::Joint::kDR);
    const auto idx = [](const JointIndices* j) { return j ? mm(j->position_index) : std::string("-"); };
    const auto ori = [](const JointIndices* j) { return j ? mm(j->orientation_index) : std::string("-"); };
    const auto within = [](const JointIndices* j) { return j ? percent(j->within_limits_percent()) : std::string("-"); };
    out.print("| {} | {} | {} | {} | {} | {} | {} | {} | {} | {} | {} | {} | {} |\n", row.studied.name,
              row.studied.robot.cable_count(), kind(row), core::to_string(row.controller),
              row.rw_max ? fmt::format("{:.3g}", row.rw_max->volume()) : "none", idx(none), idx(sr), idx(dr), ori(sr),
              ori(dr), within(sr), within(dr), dr_beats_sr(row));
  }
  out.print("\n");
  for (const RobotRow& row : rows) {
    if (!row.studied.refused.empty()) out.print("- **{}**: {}.\n", row.studied.name, row.diagnosis);
    else if (!row.diagnosis.empty()) out.print("- **{}** is infeasible as given: {}.\n", row.studied.name, row.diagnosis);
  }
  if (figure) out.print("\n![Position index per robot, SR and DR](robots_position.png)\n");
}

void write_plot(const std::string& dir, const std::vector<RobotRow>& rows) {
  {
    auto data = fmt::output_file(dir + "/robots_position.dat");
    data.print("# robot  SR_mm  DR_mm\n");
    for (const RobotRow& row : rows) {
      const JointIndices *sr = of(row, core::Joint::kSR), *dr = of(row, core::Joint::kDR);
      if (!sr || !dr) continue;
      data.print("\"{}\" {} {}\n", row.studied.name, 1e3 * sr->position_index, 1e3 * dr->position_index);
    }
  }
  studies::write_figure(dir, "robots_position", R"gp(set title "Mean position error over each robot's RW_max"
set ylabel "position index, mm (log scale)"
set logscale y
set style data histograms
set style histogram clustered gap 1
set style fill solid 0.8 border -1
set xtics rotate by -35
set bmargin 8
plot "robots_position.dat" using 2:xtic(1) title "SR", "" using 3 title "DR"
)gp");
}

}  // namespace

void write_robots(const studies::StudyContext& ctx, const std::vector<RobotRow>& rows, const RobotsSettings& s,
                  double seconds) {
  nlohmann::json table = nlohmann::json::array();
  for (const RobotRow& row : rows) table.push_back(row_json(row));
  studies::write_summary_json(ctx.out_dir, {{"study", "robots"}, {"seconds", seconds}, {"robots", table},
                                            {"settings", {{"caspr", s.caspr_dir}, {"rw_nodes", s.rw_nodes},
                                                          {"index_points", s.index_points}, {"min_tension", s.min_tension},
                                                          {"lever_arm", s.lever_arm}, {"radius", s.radius}}}});
  write_csv(ctx.out_dir, rows);
  write_plot(ctx.out_dir, rows);
  studies::wait_for_figures();  // report.md links the figure only when gnuplot rendered it
  const bool figure = std::filesystem::exists(ctx.out_dir + "/robots_position.png");
  write_report(ctx.out_dir, rows, s, figure);
}

}  // namespace cdpr::paper
