#include "paper/robots_study.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <filesystem>
#include <stdexcept>

#include "core/robot/caspr_import.hpp"
#include "core/robot/frame.hpp"
#include "studies/evaluation/evaluate_points.hpp"
#include "studies/evaluation/status_counts.hpp"
#include "studies/workspace/workspace_study.hpp"
#include <cmath>

namespace cdpr::paper {

namespace {

namespace fs = std::filesystem;

constexpr const char* kBodiesSuffix = "_bodies.xml";

std::vector<fs::path> caspr_bodies(const std::string& dir) {
  std::vector<fs::path> found;
  if (fs::is_directory(dir)) {
    for (const fs::directory_entry& e : fs::directory_iterator(dir)) {
      const std::string name = e.path().filename().string();
      if (name.size() > std::string(kBodiesSuffix).size() && name.find(kBodiesSuffix) == name.size() - std::string(kBodiesSuffix).size()) {
        found.push_back(e.path());
      }
    }
  }
  if (found.empty()) {
    throw std::invalid_argument(fmt::format("--caspr {}: no CASPR model (NAME_bodies.xml with NAME_cables.xml) in that folder; "
                                            "the repository's are in examples/caspr", dir));
  }
  std::sort(found.begin(), found.end());
  return found;
}

core::Robot with_pulley(core::Robot robot, const core::PulleyDesign& pulley) {
  robot.pulley = pulley;
  robot.cable_pulleys.clear();
  core::validate(robot);
  return robot;
}

// Why no node of the frame holds the platform: its most frequent statuses, and for a robot
// hanging below its pulleys a centre of mass above its anchors.
std::string diagnose(const core::Robot& robot, const studies::StatusCounts& counts) {
  std::vector<std::pair<std::size_t, std::string>> by;
  for (const studies::PointStatus s : studies::kPointStatusNames.values()) {
    if (counts.of(s) > 0) by.emplace_back(counts.of(s), studies::to_string(s));
  }
  std::sort(by.rbegin(), by.rend());
  std::string text = "no box of the frame's grid holds the platform at every node under the standard model (its nodes:";
  for (const auto& [n, name] : by) text += fmt::format(" {} {},", n, name);
  text.back() = ')';
  if (robot.rigid_platform() && core::hangs_below_pulleys(robot)) {
    double top = robot.anchors.front().z();
    for (const core::Vec3& b : robot.anchors) top = std::max(top, b.z());
    if (robot.center_of_mass.z() > top) {
      text += fmt::format("; its centre of mass ({:g} m) is above its highest anchor ({:g} m), so hanging from the cables alone "
                          "is unstable", robot.center_of_mass.z(), top);
    }
  }
  return text;
}

bool held(studies::PointStatus s) {
  return s == studies::PointStatus::kConverged || s == studies::PointStatus::kOverTension || s == studies::PointStatus::kSlack;
}

JointIndices joint_indices(const studies::StudyContext& ctx, const core::Robot& base, const core::AxisBox& box,
                           core::Joint joint, const RobotsSettings& s) {
  const core::PulleyDesign pulley = joint == core::Joint::kNone ? core::PulleyDesign{joint, 0.0, 0.0}
                                                                : core::PulleyDesign{joint, s.lever_arm, s.radius};
  const core::GridSpec grid = studies::index_grid(box, s.index_points);
  const std::vector<core::Vec3> points = grid.nodes();
  const std::vector<studies::PointRecord> records =
      studies::evaluate_points(with_pulley(base, pulley), points, ctx.options, ctx.engine);
  JointIndices out;
  out.joint = joint;
  out.counts = studies::count_statuses(records);
  double position = 0.0, orientation = 0.0;
  for (const studies::PointRecord& r : records) {
    out.nodes += r.status != studies::PointStatus::kOutsideFrame;
    out.node_errors.push_back(held(r.status) ? r.error : std::nan(""));
    if (!held(r.status)) continue;
    ++out.held;
    position += r.error;
    orientation += r.orientation_error;
  }
  out.position_index = out.held ? position / static_cast<double>(out.held) : std::nan("");
  out.orientation_index = out.held && base.rigid_platform() ? orientation / static_cast<double>(out.held) : std::nan("");
  return out;
}

RobotRow robot_row(const studies::StudyContext& ctx, const StudiedRobot& studied, const RobotsSettings& s) {
  RobotRow row;
  row.studied = studied;
  if (!studied.refused.empty()) {
    row.diagnosis = "not imported: " + studied.refused;
    return row;
  }
  row.fully_constrained = !core::hangs_below_pulleys(studied.robot);
  row.controller = fitting_controller(studied.robot);
  studies::StudyContext c = ctx.with_robot(studied.robot);
  c.options.model.controller = row.controller;
  if (row.controller == core::Controller::kPretensioned) c.options.model.min_tension = s.min_tension;
  const core::Frame frame(studied.robot);
  const double spacing = (frame.box_max() - frame.box_min()).maxCoeff() / (s.rw_nodes - 1);
  const studies::Workspace ws = studies::compute_workspace(
      c, {spacing, core::BoxShape::kFree, studies::RwSearch::kExhaustive}, "rw_max_" + studied.name);
  row.rw_max = ws.rw_max;
  row.rw_counts = ws.counts;
  if (!row.rw_max) {
    row.diagnosis = diagnose(studied.robot, ws.counts);
    return row;
  }
  for (const core::Joint joint : core::kJoints) row.joints.push_back(joint_indices(c, studied.robot, *row.rw_max, joint, s));
  return row;
}

}  // namespace

double JointIndices::within_limits_percent() const {
  return nodes == 0 ? std::nan("") : 100.0 * static_cast<double>(counts.feasible()) / static_cast<double>(nodes);
}

core::Controller fitting_controller(const core::Robot& robot) {
  return core::hangs_below_pulleys(robot) ? core::Controller::kStandard : core::Controller::kPretensioned;
}

std::vector<StudiedRobot> studied_robots(const RobotsSettings& settings) {
  std::vector<StudiedRobot> out;
  core::CasprImportOptions none;
  none.pulley = {core::Joint::kNone, 0.0, 0.0};
  for (const fs::path& bodies : caspr_bodies(settings.caspr_dir)) {
    const std::string file = bodies.filename().string();
    const std::string name = file.substr(0, file.size() - std::string(kBodiesSuffix).size());
    const fs::path cables = bodies.parent_path() / (name + "_cables.xml");
    StudiedRobot r{name, fmt::format("CASPR {}/{}_{{bodies,cables}}.xml", settings.caspr_dir, name), {}, ""};
    try {
      r.robot = core::import_caspr_files(bodies.string(), cables.string(), none);
    } catch (const std::invalid_argument& e) {
      r.refused = e.what();  // reported in the table, not fatal to the other robots
    }
    out.push_back(std::move(r));
  }
  for (const std::string& preset : core::preset_names()) {
    out.push_back({preset, "cdpr preset", with_pulley(core::preset_robot(preset), {core::Joint::kNone, 0.0, 0.0}), ""});
  }
  return out;
}

std::vector<RobotRow> run_robots(const studies::StudyContext& ctx, const RobotsSettings& settings) {
  std::vector<RobotRow> rows;
  for (const StudiedRobot& r : studied_robots(settings)) rows.push_back(robot_row(ctx, r, settings));
  return rows;
}

}  // namespace cdpr::paper
