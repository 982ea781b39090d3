#include "app/import_command.hpp"

#include <fmt/format.h>
#include <fmt/ostream.h>

#include <filesystem>
#include <fstream>
#include <memory>
#include <stdexcept>

#include "core/robot/caspr_import.hpp"
#include "core/robot/frame.hpp"
#include "core/robot/robot_file.hpp"
#include "studies/text_input.hpp"

namespace cdpr::app {

namespace {

struct ImportFlags {
  std::string bodies, cables, out, cable_set;
  std::string joint = "sr";
  double h = 0.100, rp = 0.0665, dead_length = 1.0, E = 110e9, diameter = 0.006, e2 = 0.0, e3 = 0.0;
  std::string axis = "0,0,1", lower_axis;
};

core::Vec3 unit_axis(const std::string& text, const std::string& flag) {
  const core::Vec3 a = studies::parse_point(text, flag);
  if (!(a.norm() > 0.0)) throw std::invalid_argument(fmt::format("{} {}: the axis must not be zero", flag, text));
  return a.normalized();  // a direction given by hand: unit by construction
}

core::CasprImportOptions import_options(const ImportFlags& f) {
  core::CasprImportOptions o;
  o.cable_set = f.cable_set;
  o.pulley.joint = core::parse_joint(f.joint);
  o.pulley.lever_arm = core::has_dimensions(o.pulley.joint) ? f.h : 0.0;
  o.pulley.radius = core::has_dimensions(o.pulley.joint) ? f.rp : 0.0;
  o.axis = unit_axis(f.axis, "--axis");
  if (!f.lower_axis.empty()) o.lower_axis = unit_axis(f.lower_axis, "--lower-axis");
  o.dead_length = f.dead_length;
  if (!(std::isfinite(o.dead_length) && o.dead_length > 0.0)) {
    throw std::invalid_argument(fmt::format("--dead-length {} m must be finite and > 0", o.dead_length));
  }
  o.young_modulus = f.E;
  o.diameter = f.diameter;
  o.law_e2 = f.e2;
  o.law_e3 = f.e3;
  return o;
}

int run_import(const ImportFlags& f, std::ostream& out) {
  const core::Robot robot = core::import_caspr_files(f.bodies, f.cables, import_options(f));
  const std::filesystem::path path(f.out);
  if (path.has_parent_path()) std::filesystem::create_directories(path.parent_path());
  std::ofstream file(f.out);
  if (!file) throw std::invalid_argument(fmt::format("cannot write \"{}\"", f.out));
  file << core::robot_to_json(robot) << '\n';
  fmt::print(out, "{}: {} cables, platform {:g} kg, tensions in [{:g}, {:g}] N, {} pulleys (h = {:g} m, r_p = {:g} m), "
                  "frame z in [{:g}, {:g}] m\nwrote {}\n",
             robot.name, robot.cable_count(), robot.platform_mass, robot.cable.min_tension, robot.cable.max_tension,
             core::display_name(robot.pulley.joint), robot.pulley.lever_arm, robot.pulley.radius,
             core::Frame(robot).floor(), core::Frame(robot).ceiling(), f.out);
  return 0;
}

}  // namespace

std::function<int(std::ostream& out)> add_import_command(CLI::App& app) {
  auto flags = std::make_shared<ImportFlags>();
  CLI::App* import = app.add_subcommand("import", "convert robots described by other tools into cdpr robot files");
  import->require_subcommand(1);
  CLI::App* caspr = import->add_subcommand(
      "caspr", "a single-body spatial model of CASPR's library (its _bodies.xml and _cables.xml) as a robot file; what "
               "CASPR does not describe comes from the flags, and the file's \"sources\" say where each value came from");
  caspr->add_option("bodies", flags->bodies, "CASPR bodies file (…_bodies.xml)")->required()->check(CLI::ExistingFile);
  caspr->add_option("cables", flags->cables, "CASPR cables file (…_cables.xml)")->required()->check(CLI::ExistingFile);
  caspr->add_option("--out", flags->out, "robot file to write (JSON)")->required();
  caspr->add_option("--cable-set", flags->cable_set, "cable_set id (default: the file's default_cable_set)");
  caspr->add_option("--joint", flags->joint, "pulley joint of every cable: none, sr or dr (default sr)");
  caspr->add_option("--h", flags->h, "pulley lever arm h, m (default 0.100, the paper's)");
  caspr->add_option("--rp", flags->rp, "pulley radius r_p, m (default 0.0665, the paper's)");
  caspr->add_option("--axis", flags->axis, "swivel axis X,Y,Z of the pulleys (normalised; default 0,0,1)");
  caspr->add_option("--lower-axis", flags->lower_axis,
                    "swivel axis X,Y,Z of the pulleys below CASPR's start pose q_initial (default: --axis)");
  caspr->add_option("--dead-length", flags->dead_length, "|A_i C_i|, the cable from winch to pulley, m (default 1)");
  caspr->add_option("--E", flags->E, "Young's modulus of the cables, Pa (default 110e9)");
  caspr->add_option("--diameter", flags->diameter, "cable diameter, m (default 0.006)");
  caspr->add_option("--law-e2", flags->e2, "cable law's E2, Pa (default 0: linear)");
  caspr->add_option("--law-e3", flags->e3, "cable law's E3, Pa (default 0)");
  return [caspr, flags](std::ostream& out) { return caspr->parsed() ? run_import(*flags, out) : -1; };
}

}  // namespace cdpr::app
