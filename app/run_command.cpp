#include "app/run_command.hpp"

#include <fmt/format.h>
#include <fmt/ostream.h>

#include <algorithm>
#include <chrono>
#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <memory>
#include <sstream>
#include <thread>

#include "app/study_options.hpp"
#include "engine/cluster.hpp"
#include "engine/hash.hpp"
#include "engine/interruption.hpp"
#include "engine/progress.hpp"
#include "engine/stage_cache.hpp"
#include "studies/output/html_report.hpp"
#include "studies/plan/expectation_output.hpp"
#include "studies/plan/measured_plan.hpp"
#include "studies/plan/plan_file.hpp"
#include "studies/plan/plan_output.hpp"
#include "studies/plan/plan_overrides.hpp"
#include "studies/plan/plan_run.hpp"

namespace cdpr::app {

namespace {

// The exit status when an expectation of the plan fails (as `cdpr check` when a claim does).
constexpr int kExpectationFailed = 3;

struct RunFlags {
  std::string plan;
  std::string out;
  std::string junit;  ///< "": no JUnit file
  bool design_only = false;  ///< write the run sheet, run nothing
  int threads = 0;
  bool resume = false;
  bool quiet = false;
  bool cold_starts = false;
  bool no_html = false;  ///< no report.html beside report.md
  std::optional<std::string> rw_search;  ///< none: as the plan says
  double max_memory_gib = engine::kDefaultMemoryBudget / (1024.0 * 1024 * 1024);
  std::size_t points = 0;   ///< 0: as the plan says
  std::string index_rule;   ///< empty: as the plan says
  std::size_t samples = 0;  ///< 0: as the plan says
  double rw_spacing = 0.0;  ///< 0: as the plan says
  double rank_timeout = engine::kDefaultRankTimeout;
  StudyOptions options;
};

std::string file_text(const std::string& path) {
  std::ifstream in(path);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

// A plan file changed since the checkpoint is refused, not mixed with it.
void guard_checkpoint(const std::string& out_dir, const std::string& plan_text, bool resume) {
  const std::string path = out_dir + "/.checkpoint/plan.hash";
  const std::string hash = fmt::format("{:016x}", engine::fnv1a(plan_text.data(), plan_text.size()));
  if (resume && std::filesystem::exists(path)) {
    std::string stored;
    std::ifstream(path) >> stored;
    if (stored != hash) {
      throw std::invalid_argument(fmt::format("the plan file changed since the checkpoint in {}/.checkpoint; run "
                                              "without --resume (or restore the plan) rather than mix the two",
                                              out_dir));
    }
  }
  std::filesystem::create_directories(out_dir + "/.checkpoint");
  std::ofstream(path) << hash << '\n';
}

// Worker threads of each rank: as asked, or the machine's cores shared by its ranks.
int rank_threads(int asked, const engine::Cluster& cluster) {
  if (asked > 0 || cluster.local_size() <= 1) return asked;
  return std::max(1, static_cast<int>(std::thread::hardware_concurrency()) / cluster.local_size());
}

// Each rank keeps the stages it computed in a file of its own (OUT/.checkpoint/stages.json
// in one process, stages.rank<r>.json under MPI).
std::string stage_file(const std::string& out_dir, const engine::Cluster& cluster) {
  return cluster.single() ? out_dir + "/.checkpoint/stages.json"
                          : fmt::format("{}/.checkpoint/stages.rank{}.json", out_dir, cluster.rank());
}

// Every stage file in the checkpoint but this rank's: a stage is reused on --resume whichever
// rank (of whichever job) computed it.
std::vector<std::string> other_stage_files(const std::string& out_dir, const engine::Cluster& cluster) {
  std::vector<std::string> files;
  const std::filesystem::path folder = out_dir + "/.checkpoint";
  if (!std::filesystem::is_directory(folder)) return files;
  const std::string mine = std::filesystem::path(stage_file(out_dir, cluster)).filename().string();
  for (const auto& entry : std::filesystem::directory_iterator(folder)) {
    const std::string name = entry.path().filename().string();
    if (name != mine && name.rfind("stages", 0) == 0 && entry.path().extension() == ".json") {
      files.push_back(entry.path().string());
    }
  }
  std::sort(files.begin(), files.end());  // the same order on every rank and every run
  return files;
}

// Fault injection for the cluster tests: CDPR_FAULT=kill|stall, CDPR_FAULT_RANK=r and
// CDPR_FAULT_AFTER_STAGES=n make rank r die (SIGKILL) or hang (an hour's sleep) right
// after it stored n stages.
void inject_fault(engine::StageCache* stages, const engine::Cluster& cluster) {
  const char* fault = std::getenv("CDPR_FAULT");
  const char* rank = std::getenv("CDPR_FAULT_RANK");
  const char* after = std::getenv("CDPR_FAULT_AFTER_STAGES");
  if (fault == nullptr || rank == nullptr || after == nullptr || std::atoi(rank) != cluster.rank()) return;
  const bool kill = std::string(fault) == "kill";
  auto left = std::make_shared<int>(std::atoi(after));
  stages->after_store([left, kill] {
    if (--*left > 0) return;
    if (kill) std::raise(SIGKILL);
    std::this_thread::sleep_for(std::chrono::hours(1));
  });
}

studies::StudyContext run_context(const RunFlags& flags, const studies::Plan& plan,
                                  const std::shared_ptr<const engine::Cluster>& cluster, std::ostream& out) {
  studies::ContextSettings s;
  s.robot = studies::plan_robot(plan);
  s.options = studies::plan_options(plan);
  s.threads = rank_threads(flags.threads, *cluster);
  s.resume = flags.resume;
  s.cold_starts = flags.cold_starts;
  s.progress = !flags.quiet && cluster->rank() == 0 && engine::Progress::stderr_is_terminal();
  s.out_dir = flags.out;
  s.log = cluster->rank() == 0 ? &out : nullptr;  // one voice: rank 0 speaks for the job
  s.memory_budget = flags.max_memory_gib * 1024.0 * 1024 * 1024;
  s.stage_file = stage_file(flags.out, *cluster);
  s.other_stage_files = other_stage_files(flags.out, *cluster);
  s.cluster = cluster;
  studies::StudyContext ctx = studies::make_context(s);
  inject_fault(ctx.stages.get(), *cluster);
  return ctx;
}

studies::Plan load_plan(const RunFlags& flags) {
  studies::Plan plan = studies::load_plan_file(flags.plan);
  studies::apply_overrides(
      {flags.points, flags.index_rule, flags.samples, flags.rw_spacing, flags.rw_search.value_or(""), "--samples"}, &plan);
  return plan;
}

// The run sheet alone, to take to a real robot (`cdpr analyze` reads the values back).
int write_design_only(const RunFlags& flags, const studies::StudyContext& ctx, const studies::Plan& plan, std::ostream& out) {
  const studies::PlanResult design = studies::plan_design(ctx, plan);
  std::filesystem::create_directories(flags.out);
  studies::write_run_sheet(flags.out + "/design.csv", design);
  fmt::print(out, "wrote {}/design.csv: {} runs in run order; fill in {} and run `cdpr analyze {} --responses FILE.csv`\n",
             flags.out, design.runs.size(), fmt::join(design.value_names, ", "), flags.plan);
  return 0;
}

int run_plan_on(RunFlags& flags, const std::shared_ptr<const engine::Cluster>& cluster, std::ostream& out) {
  const studies::Plan plan = load_plan(flags);
  if (flags.out.empty()) flags.out = "out/" + plan.name;
  const studies::StudyContext ctx = run_context(flags, plan, cluster, out);
  if (flags.design_only) return write_design_only(flags, ctx, plan, out);  // validates the plan itself
  studies::validate_plan(ctx, plan);  // a broken plan stops here, before any run
  if (cluster->rank() == 0) guard_checkpoint(flags.out, file_text(flags.plan), flags.resume);
  cluster->barrier("the checkpoint folder");
  const studies::PlanResult result = studies::run_plan(ctx, plan);
  // Every rank has written its last stage file before rank 0 removes the checkpoint folder.
  cluster->barrier("the end of the runs");
  if (!cluster->single()) {
    // Every rank's account (the smallest collective time is the cost of the gathers alone:
    // the last rank to arrive waits for nothing else).
    fmt::print(stderr, "cdpr: {}: {} threads, {:.3f} s in collectives, {} bytes received\n", cluster->describe(),
               ctx.engine.threads, cluster->collective_seconds(), cluster->gathered_bytes());
  }
  if (cluster->rank() != 0) return 0;  // rank 0 holds every result and writes them
  studies::write_plan(ctx, result);
  if (!flags.junit.empty()) studies::write_junit(flags.junit, plan.name, result.expectations);
  engine::throw_if_interrupted();
  std::filesystem::remove_all(flags.out + "/.checkpoint");
  if (!flags.no_html && cluster->rank() == 0) studies::write_report_html(flags.out);
  if (!cluster->single()) fmt::print(out, "{} ranks × {} threads\n", cluster->size(), ctx.engine.threads);
  studies::print_expectations(out, result.expectations);
  fmt::print(out, "wrote {}\n", flags.out);
  return studies::all_hold(result.expectations) ? 0 : kExpectationFailed;
}

int run_plan_command(RunFlags& flags, const CLI::App& command, std::ostream& out) {
  flags.options.apply(command);
  const std::shared_ptr<const engine::Cluster> cluster = engine::job_cluster(flags.rank_timeout);
  if (cluster->single()) return run_plan_on(flags, cluster, out);
  // Under MPI an error on one rank ends the job, naming the rank; the others would wait.
  try {
    return run_plan_on(flags, cluster, out);
  } catch (const engine::Interrupted& e) {
    cluster->abort(fmt::format("{} (the checkpoint is kept: --resume goes on)", e.what()), 130);
  } catch (const std::exception& e) {
    cluster->abort(e.what(), 2);
  }
  return 2;  // not reached: abort ends the job
}

}  // namespace

std::function<int(std::ostream& out)> add_run_command(CLI::App& app) {
  auto flags = std::make_shared<RunFlags>();
  CLI::App* cmd = app.add_subcommand("run", "a designed experiment from a plan file (TOML): factors, responses, effects");
  cmd->add_option("plan", flags->plan, "the plan file (see plans/*.toml)")->required();
  cmd->add_option("--out", flags->out, "output folder (default out/<plan name>)");
  cmd->add_flag("--resume", flags->resume, "go on from the checkpoint an interrupted run left in --out");
  cmd->add_flag("--design-only", flags->design_only,
               "write the run sheet (DIR/design.csv: run order, standard order, factor levels in natural units) and "
               "run nothing: the responses measured on a real robot go to `cdpr analyze`");
  cmd->add_option("--junit", flags->junit,
                  "also write the plan's expectations ([[expect]]) as a JUnit XML file, a test case each, for CI "
                  "test reporters; the exit status is 3 when one fails");
  cmd->add_flag("--quiet", flags->quiet, "no progress on stderr");
  cmd->add_flag("--cold-starts", flags->cold_starts,
                "solve every point from its desired pose, never from its solved neighbour (docs/performance.md)");
  cmd->add_flag("--no-html", flags->no_html, "no report.html beside report.md");
  cmd->add_option("--rw-search", flags->rw_search,
                  "override how every RW_max finds its feasible nodes: columns or exhaustive (default: the plan's "
                  "[rw_max] search, columns)");
  cmd->add_option("--index-rule", flags->index_rule,
                  "override every global index's rule: grid, surrogate or fast (= surrogate)");
  flags->options.add(*cmd, {studies::StudyOption::within("--threads", "worker threads (0: all cores)", &flags->threads, 0,
                                                         engine::kMaxThreads),
                            studies::StudyOption::above("--max-memory", "largest point set a run may hold, GiB",
                                                        &flags->max_memory_gib, 0.0, 1024.0),
                            studies::StudyOption::within("--points",
                                                         "override every global index's and max_error grid's N (0: the plan's)",
                                                         &flags->points, 0),
                            studies::StudyOption::within("--rw-spacing", "override the RW_max grid spacing, m (0: the plan's)",
                                                         &flags->rw_spacing, 0.0),
                            studies::StudyOption::within("--samples", "override a sampling design's samples (0: the plan's)",
                                                         &flags->samples, 0, studies::kMaxPlanSamples),
                            studies::StudyOption::above("--rank-timeout",
                                                        "under MPI, longest wait for the other ranks at a gather, s",
                                                        &flags->rank_timeout, 0.0, 1e7)});
  return [flags, cmd](std::ostream& out) { return *cmd ? run_plan_command(*flags, *cmd, out) : -1; };
}

}  // namespace cdpr::app
