#include "app/view_command.hpp"

#include <fmt/format.h>
#include <fmt/ostream.h>

#include <filesystem>
#include <fstream>
#include <memory>

#include "app/model_flags.hpp"
#include "core/robot/frame.hpp"
#include "studies/output/view_output.hpp"
#include "studies/text_input.hpp"

namespace cdpr::app {

namespace {

struct ViewFlags {
  ModelFlags model;
  std::string at, study, csv;
  std::string out = "out/view.html";
};

// The node CSV of a study folder: --csv, or the first of its plane, path, volume or records files.
std::string field_csv(const ViewFlags& f) {
  if (!f.csv.empty()) return f.csv;
  for (const char* name : {"plane.csv", "path.csv", "records.csv", "volume.csv"}) {
    const std::filesystem::path path = std::filesystem::path(f.study) / name;
    if (std::filesystem::exists(path)) return path.string();
  }
  return "";
}

int run_view(const ViewFlags& f, std::ostream& out) {
  const core::EquilibriumModel model(f.model.robot_model(), f.model.evaluation_options());
  const core::Frame frame(model.robot());
  // Default: the frame's centre, halfway between its floor and its ceiling.
  const core::Vec3 p_des = f.at.empty() ? core::Vec3(frame.centre().x(), frame.centre().y(), 0.5 * (frame.floor() + frame.ceiling()))
                                        : studies::parse_point(f.at, "--at");
  studies::RobotScene scene = studies::robot_scene(model, p_des, std::nullopt);
  if (!f.study.empty()) {
    if (!std::filesystem::is_directory(f.study)) throw std::invalid_argument(fmt::format("--study {}: no such folder", f.study));
    studies::add_study_boxes(f.study, &scene);
  }
  const std::string csv = f.study.empty() && f.csv.empty() ? "" : field_csv(f);
  if (!csv.empty()) scene.field = studies::read_scene_field(csv);
  const std::filesystem::path path(f.out);
  if (path.has_parent_path()) std::filesystem::create_directories(path.parent_path());
  std::ofstream file(f.out);
  if (!file) throw std::invalid_argument(fmt::format("cannot write \"{}\"", f.out));
  file << studies::view_html(scene);
  fmt::print(out, "{}: {} cables, pose {} (error {:.2f} mm){}{}\nwrote {}\n", scene.robot, scene.cables.size(),
             core::to_string(scene.equilibrium.status), 1e3 * scene.equilibrium.error,
             scene.field ? fmt::format(", {} nodes of {}", scene.field->rows.size(), csv) : "",
             scene.boxes.empty() ? "" : fmt::format(", {} boxes", scene.boxes.size()), f.out);
  return 0;
}

}  // namespace

std::function<int(std::ostream& out)> add_view_command(CLI::App& app) {
  auto flags = std::make_shared<ViewFlags>();
  CLI::App* cmd = app.add_subcommand(
      "view", "the robot in 3-D in one self-contained page: frame, pulleys with their axes and lever arms, winches, cables "
              "coloured by tension, the desired and reached pose, a study's RW_max and RW_C and its error field; rotate, "
              "zoom, click a node for its CSV row");
  flags->model.add_to(*cmd);
  cmd->add_option("--at", flags->at, "desired pose X,Y,Z, m (default: the frame's centre at mid-height)");
  cmd->add_option("--study", flags->study, "a study's output folder: its summary.json's boxes and its node CSV");
  cmd->add_option("--csv", flags->csv, "the node CSV to draw (default: the study's plane.csv, path.csv, records.csv or volume.csv)");
  cmd->add_option("--out", flags->out, "the page to write (default out/view.html)");
  return [cmd, flags](std::ostream& out) { return cmd->parsed() ? run_view(*flags, out) : -1; };
}

}  // namespace cdpr::app
