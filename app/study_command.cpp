#include "app/study_command.hpp"

#include <fmt/format.h>
#include <fmt/ostream.h>

#include <fmt/ranges.h>

#include <algorithm>
#include <chrono>
#include <filesystem>
#include <memory>

#include "app/model_flags.hpp"
#include "app/study_options.hpp"
#include "app/study_registry.hpp"
#include "engine/interruption.hpp"
#include "engine/progress.hpp"
#include "engine/stage_cache.hpp"
#include "studies/output/gnuplot.hpp"
#include "studies/output/html_report.hpp"

namespace cdpr::app {

namespace {

/// Largest --max-memory accepted, GiB: beyond any machine this runs on, so that a typo
/// cannot disable the check.
constexpr double kMaxMemoryGiB = 1024.0;

struct EngineFlags {
  std::string out;
  int threads = 0;
  bool resume = false;
  bool cold_starts = false;
  bool quiet = false;
  bool timing = false;
  bool no_html = false;
  double max_memory_gib = engine::kDefaultMemoryBudget / (1024.0 * 1024 * 1024);
};

// One study on the command line: its CLI11 command and everything bound to it.
struct StudyCommand {
  std::unique_ptr<studies::Study> study;
  CLI::App* command = nullptr;
  ModelFlags model;
  EngineFlags engine;
  StudyOptions options;
};

void add_engine_flags(StudyCommand& c) {
  CLI::App& cmd = *c.command;
  c.engine.out = c.study->default_out();
  cmd.add_option("--out", c.engine.out, "output folder (CSV, summary.json, figures)")->capture_default_str();
  cmd.add_flag("--resume", c.engine.resume, "go on from the checkpoint an interrupted run left in --out");
  cmd.add_flag("--quiet", c.engine.quiet, "no progress on stderr");
  cmd.add_flag("--cold-starts", c.engine.cold_starts,
               "solve every point from its desired pose, never from its solved neighbour (the same statuses, poses "
               "within 1e-9 m: docs/performance.md)");
  cmd.add_flag("--timing", c.engine.timing, "print the time and rate of every evaluation");
  cmd.add_flag("--no-html", c.engine.no_html, "no report.html beside each report.md");
  c.options.add(cmd, {studies::StudyOption::within("--threads", "worker threads (0: all cores)", &c.engine.threads, 0,
                                                   engine::kMaxThreads),
                      studies::StudyOption::above("--max-memory", "largest point set a study may hold, GiB",
                                                  &c.engine.max_memory_gib, 0.0, kMaxMemoryGiB)});
}

std::string command_name(const StudyCommand& c) {
  return (c.study->top_level() ? "" : "study ") + c.study->name();
}

// The studies that set the robot or its pulleys themselves refuse those flags rather than
// accept and ignore them, and say which commands take them.
void refuse_fixed_flags(const StudyCommand& c, const std::vector<StudyCommand>& all) {
  for (const std::string& flag : c.study->fixed_model_flags()) {
    if (c.command->count(flag) == 0) continue;
    std::vector<std::string> taking = {"point", "bench solver"};
    for (const StudyCommand& other : all) {
      const auto& fixed = other.study->fixed_model_flags();
      if (std::find(fixed.begin(), fixed.end(), flag) == fixed.end()) taking.push_back(command_name(other));
    }
    throw std::invalid_argument(fmt::format("cdpr {}: {} is not used here ({}); it applies to {}", command_name(c), flag,
                                            c.study->fixed_reason(), fmt::join(taking, ", ")));
  }
}

studies::StudyContext context(const StudyCommand& c, std::ostream& out) {
  studies::ContextSettings s;
  s.robot = c.model.robot_model();
  s.options = c.model.evaluation_options();
  s.threads = c.engine.threads;
  s.resume = c.engine.resume;
  s.cold_starts = c.engine.cold_starts;
  s.progress = !c.engine.quiet && engine::Progress::stderr_is_terminal();
  s.out_dir = c.engine.out;
  s.log = &out;
  s.verbose_timing = c.engine.timing;
  s.timed = c.engine.timing;
  s.memory_budget = c.engine.max_memory_gib * 1024.0 * 1024 * 1024;
  s.stage_file = c.engine.out + "/.checkpoint/stages.json";
  return studies::make_context(s);
}

// The run's table (--timing), and the figures' share, which lies inside its parts.
void print_timing(const engine::RunTiming& timing, double seconds, std::ostream& out) {
  timing.print(out, seconds);
  fmt::print(out, "  gnuplot rendered the figures in {:.3f} s ({:.1f} % of the run) on a thread of its own, beside the parts above\n",
             studies::figure_seconds(), 100.0 * studies::figure_seconds() / seconds);
}

int run_study(StudyCommand& c, const std::vector<StudyCommand>& all, std::ostream& out) {
  refuse_fixed_flags(c, all);
  c.options.apply(*c.command);
  const studies::StudyContext ctx = context(c, out);
  if (ctx.options.model.cables == core::CableModel::kAll && !c.study->takes_every_cable()) {
    throw std::invalid_argument(fmt::format("cdpr {}: --cables all is not used here: the paper's studies reproduce its "
                                            "three-cable model (best3); point, path, plane, volume, workspace and "
                                            "plan files take it", command_name(c)));
  }
  c.study->validate(ctx);  // every bad value is refused here, before any work
  const auto start = std::chrono::steady_clock::now();
  const int code = ctx.timed("the study: " + command_name(c), [&] { return c.study->run(ctx); });
  ctx.timed("figures still rendering when the study ended (gnuplot)", studies::wait_for_figures);
  engine::throw_if_interrupted();  // a Ctrl-C after the last evaluation still counts
  std::filesystem::remove_all(ctx.out_dir + "/.checkpoint");  // complete: nothing to resume
  if (!c.engine.no_html) ctx.timed("report.html", [&] { studies::write_report_htmls(ctx.out_dir); });
  if (ctx.timing) print_timing(*ctx.timing, std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count(), out);
  if (!c.study->top_level()) fmt::print(out, "wrote {}\n", ctx.out_dir);
  return code;
}

}  // namespace

std::function<int(std::ostream& out)> add_study_commands(CLI::App& app) {
  auto commands = std::make_shared<std::vector<StudyCommand>>();
  CLI::App* study = app.add_subcommand("study", "the paper's studies and the workspace study");
  study->require_subcommand(1);
  std::vector<std::unique_ptr<studies::Study>> all = registered_studies();
  commands->resize(all.size());
  for (std::size_t i = 0; i < all.size(); ++i) {
    StudyCommand& c = (*commands)[i];
    c.study = std::move(all[i]);
    CLI::App& parent = c.study->top_level() ? app : *study;
    c.command = parent.add_subcommand(c.study->name(), c.study->description());
    c.model.defaults = c.study->model_defaults();
    c.model.robot = c.study->default_robot();
    c.model.add_to(*c.command, c.study->fixed_model_flags());
    add_engine_flags(c);
    c.options.add(*c.command, c.study->options());
  }
  return [commands](std::ostream& out) -> int {
    for (StudyCommand& c : *commands) {
      if (*c.command) return run_study(c, *commands, out);
    }
    return -1;
  };
}

}  // namespace cdpr::app
