#include "studies/cli/study_command.hpp"

#include <fmt/format.h>
#include <fmt/ostream.h>

#include <filesystem>
#include <map>
#include <memory>

#include "studies/cli/model_flags.hpp"
#include "studies/engine/progress.hpp"
#include "studies/section3/section3_study.hpp"
#include "studies/experiments/optimum_study.hpp"
#include "studies/experiments/paper_doe_study.hpp"
#include "studies/experiments/young_study.hpp"
#include "studies/paper/conclusion_checks.hpp"
#include "studies/paper/paper_study.hpp"
#include "studies/engine/interruption.hpp"
#include "studies/workspace_study.hpp"

namespace cdpr::cli {

namespace {

struct StudyFlags {
  ModelFlags model;
  std::map<std::string, std::string> out_by_command;  ///< --out of each subcommand
  int threads = 0;
  bool resume = false;
  bool quiet = false;
  bool timing = false;
  std::string from, to;
  studies::Section3Settings settings;
  std::vector<double> limits;
  bool no_check = false;
  bool no_volume_csv = false;
  studies::WorkspaceSettings workspace;
  studies::ExperimentSettings experiment;
  studies::OptimumSettings optimum;
  studies::YoungSettings young;
  std::string sr_star, dr_star;
  studies::PaperStudySettings paper;
  studies::CheckSettings check;
};

core::PulleyDesign parse_pulley(const std::string& text, core::Joint joint, const std::string& flag) {
  const std::vector<double> v = parse_numbers(text, 2, flag, "H,RP in m (e.g. 0.1077,0.035)");
  return {joint, v[0], v[1]};
}

void add_engine_flags(CLI::App& cmd, StudyFlags& flags, const std::string& default_out) {
  // One --out per subcommand: each has its own default folder.
  std::string& out = flags.out_by_command[cmd.get_name()];
  out = default_out;
  cmd.add_option("--out", out, "output folder (CSV, summary.json, figures)")->capture_default_str();
  cmd.add_option("--threads", flags.threads, "worker threads (0: all cores)")->capture_default_str();
  cmd.add_flag("--resume", flags.resume, "go on from the checkpoint an interrupted run left in --out");
  cmd.add_flag("--quiet", flags.quiet, "no progress on stderr");
  cmd.add_flag("--timing", flags.timing, "print the time and rate of every evaluation");
}

studies::StudyContext context(const StudyFlags& flags, const std::string& command, std::ostream& out) {
  const std::string& out_dir = flags.out_by_command.at(command);
  studies::StudyContext ctx;
  ctx.robot = flags.model.robot_model();
  ctx.options = flags.model.evaluation_options();
  ctx.engine.threads = flags.threads;
  ctx.engine.resume = flags.resume;
  ctx.engine.progress = !flags.quiet && studies::Progress::stderr_is_terminal();
  ctx.out_dir = out_dir;
  ctx.log = &out;
  ctx.verbose_timing = flags.timing;
  ctx.stages = std::make_shared<studies::StageCache>(out_dir + "/.checkpoint/stages.json", flags.resume);
  return ctx;
}

}  // namespace

std::function<int(std::ostream& out)> add_study_command(CLI::App& app) {
  auto flags = std::make_shared<StudyFlags>();
  CLI::App* study = app.add_subcommand("study", "the paper's studies (§3)");
  study->require_subcommand(1);

  CLI::App* path = study->add_subcommand("path", "error along a straight path (Fig. 10, 11)");
  CLI::App* plane = study->add_subcommand("plane", "error and chosen set over a horizontal plane (Fig. 9, 12)");
  CLI::App* volume = study->add_subcommand("volume", "error-limited volumes V_L and R_V (Fig. 13, 14)");
  CLI::App* section3 = study->add_subcommand(
      "section3", "path, plane and volume for CDPR3/CDPR4 x SR/DR, beside the paper's numbers");
  CLI::App* workspace = study->add_subcommand(
      "workspace", "feasible workspace on a grid and RW_max, the largest feasible box");
  workspace->add_option("--spacing", flags->workspace.spacing, "grid spacing, m")->capture_default_str();
  CLI::App* doe = study->add_subcommand(
      "doe", "the paper's 2^3 plan on CDPR4: RW_max, RW_C, global index, effects (Table 2, Fig. 15-16)");
  doe->add_option("--points", flags->experiment.points, "N, points of the global index grid in RW_C")
      ->capture_default_str();
  doe->add_option("--rw-spacing", flags->experiment.rw_spacing, "grid spacing of the RW_max searches, m")
      ->capture_default_str();
  CLI::App* optimum = study->add_subcommand(
      "optimum", "global index over (r_p, h), lines D_SR and D_DR, optimal pulleys (Fig. 17, Table 3)");
  optimum->add_option("--points", flags->optimum.points, "N, points of each global index")->capture_default_str();
  optimum->add_option("--rw-spacing", flags->optimum.rw_spacing, "grid spacing of the RW_max searches, m")
      ->capture_default_str();
  optimum->add_option("--n-rp", flags->optimum.n_rp, "r_p values")->capture_default_str();
  optimum->add_option("--n-h", flags->optimum.n_h, "h values")->capture_default_str();
  CLI::App* young = study->add_subcommand(
      "young", "Young's modulus sweep for SR* and DR*: index bands and path crossings (Fig. 18, 19)");
  young->add_option("--points", flags->young.points, "N, points of each global index")->capture_default_str();
  young->add_option("--rw-spacing", flags->young.rw_spacing, "grid spacing of the RW_max searches, m")
      ->capture_default_str();
  young->add_option("--n-e", flags->young.n_e, "values of E from 67.2 to 137.2 GPa")->capture_default_str();
  young->add_option("--sr-star", flags->sr_star, "SR* pulley H,RP in m (default Table 3: 0.1077,0.035)");
  young->add_option("--dr-star", flags->dr_star, "DR* pulley H,RP in m (default Table 3: 0.100,0.080)");
  CLI::App* paper = study->add_subcommand(
      "paper", "every study of the paper at its resolution, all figures, report.md beside the paper");
  paper->add_flag("--quick", flags->paper.quick, "reduced resolution (N = 8000): under a minute");
  CLI::App* check = app.add_subcommand(
      "check", "the paper's qualitative conclusions at reduced resolution; non-zero exit on any failure");
  check->add_option("--points", flags->check.points, "N, points of each global index")->capture_default_str();
  check->add_option("--flip-effect", flags->check.flip_effect,
                    "negate one effect (e.g. J:r_p) before checking, to see the checks fail");
  for (CLI::App* cmd : {path, plane, volume, section3, workspace, doe, optimum, young, paper, check}) {
    flags->model.add_to(*cmd);
    add_engine_flags(*cmd, *flags, cmd == paper ? "out" : "out/" + cmd->get_name());
  }
  path->add_option("--from", flags->from, "start X,Y,Z (m); default: the paper's path");
  path->add_option("--to", flags->to, "end X,Y,Z (m); default: the paper's path");
  for (CLI::App* cmd : {path, section3}) {
    cmd->add_option("--spacing", flags->settings.path.spacing, "path point spacing, m")->capture_default_str();
  }
  for (CLI::App* cmd : {plane, section3}) {
    cmd->add_option("--z", flags->settings.plane.z, "plane height, m")->capture_default_str();
    cmd->add_option("--n", flags->settings.plane.n, "plane grid nodes per side")->capture_default_str();
  }
  for (CLI::App* cmd : {volume, section3}) {
    cmd->add_option("--limit", flags->limits, "error limits, m (repeat or comma-separate; default 0.05,0.15)")
        ->delimiter(',');
    cmd->add_option("--cell", flags->settings.volume.spacing, "volume cell side, m")->capture_default_str();
    cmd->add_flag("--no-check", flags->no_check, "skip the half-spacing convergence check");
  }
  for (CLI::App* cmd : {volume, section3, paper}) {
    cmd->add_flag("--no-volume-csv", flags->no_volume_csv,
                  "do not write volume.csv (one row per cell, about 100 MB per volume at 5 cm cells)");
  }

  const std::vector<CLI::App*> commands = {path, plane, volume, section3, workspace, doe, optimum, young, paper, check};
  return [flags, commands, path, plane, volume, section3, workspace, doe, optimum, young, paper,
          check](std::ostream& out) -> int {
    CLI::App* fired = nullptr;
    for (CLI::App* cmd : commands) {
      if (*cmd) fired = cmd;
    }
    if (!fired) return -1;
    // The studies of §3 fix the robots, those of §4-5 also the pulleys: say so rather than
    // accept a flag and ignore it.
    std::vector<std::string> fixed;
    if (fired == section3) fixed = {"--robot", "--joint"};
    if (fired == doe || fired == optimum || fired == paper || fired == check) fixed = {"--robot", "--joint", "--h", "--rp"};
    if (fired == young) fixed = {"--robot", "--joint", "--h", "--rp", "--E"};
    for (const std::string& flag : fixed) {
      if (fired->count(flag) > 0) {
        throw std::invalid_argument(fmt::format(
            "cdpr {}: {} is not used here ({}); it applies to point, path, plane, volume and workspace",
            fired == check ? "check" : "study " + fired->get_name(), flag,
            fired == section3 ? "the study runs CDPR3 and CDPR4 with SR and DR pulleys"
            : fired == young  ? "the study sweeps E for the pulleys SR* and DR* (--sr-star, --dr-star)"
                              : "the plan sets the robot (CDPR4) and its pulleys"));
      }
    }
    studies::StudyContext ctx = context(*flags, fired->get_name(), out);
    studies::Section3Settings settings = flags->settings;
    if (!flags->limits.empty()) settings.volume.limits = flags->limits;
    settings.volume.convergence_check = !flags->no_check;
    settings.volume.write_csv = !flags->no_volume_csv;
    if (*path) {
      if (!flags->from.empty()) settings.path.from = parse_point(flags->from, "--from");
      if (!flags->to.empty()) settings.path.to = parse_point(flags->to, "--to");
      if (settings.path.from) core::require_inside_frame(ctx.robot, *settings.path.from);
      if (settings.path.to) core::require_inside_frame(ctx.robot, *settings.path.to);
      studies::run_path_study(ctx, settings.path);
    } else if (*plane) {
      studies::run_plane_study(ctx, settings.plane);
    } else if (*volume) {
      studies::run_volume_study(ctx, settings.volume);
    } else if (*check) {
      const bool passed = studies::run_conclusion_checks(ctx, flags->check, out);
      studies::throw_if_interrupted();
      std::filesystem::remove_all(ctx.out_dir + "/.checkpoint");
      return passed ? 0 : 3;
    } else if (*paper) {
      studies::PaperStudySettings paper_settings = flags->paper;
      paper_settings.volume_csv = !flags->no_volume_csv;
      studies::run_paper_study(ctx, paper_settings);
    } else if (*optimum) {
      studies::run_optimum_study(ctx, flags->optimum);
    } else if (*young) {
      studies::YoungSettings young_settings = flags->young;
      if (!flags->sr_star.empty()) young_settings.sr = parse_pulley(flags->sr_star, core::Joint::kSR, "--sr-star");
      if (!flags->dr_star.empty()) young_settings.dr = parse_pulley(flags->dr_star, core::Joint::kDR, "--dr-star");
      studies::run_young_study(ctx, young_settings);
    } else if (*doe) {
      studies::run_paper_doe_study(ctx, flags->experiment);
    } else if (*workspace) {
      studies::run_workspace_study(ctx, flags->workspace);
    } else {
      studies::run_section3_study(ctx, settings);
    }
    studies::throw_if_interrupted();  // a Ctrl-C after the last evaluation still counts
    std::filesystem::remove_all(ctx.out_dir + "/.checkpoint");  // complete: nothing to resume
    fmt::print(out, "wrote {}\n", ctx.out_dir);
    return 0;
  };
}

}  // namespace cdpr::cli
