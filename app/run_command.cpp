#include "app/run_command.hpp"

#include <fmt/format.h>
#include <fmt/ostream.h>

#include <filesystem>
#include <fstream>
#include <memory>
#include <sstream>

#include "app/study_options.hpp"
#include "engine/hash.hpp"
#include "engine/interruption.hpp"
#include "engine/progress.hpp"
#include "engine/stage_cache.hpp"
#include "studies/plan/plan_file.hpp"
#include "studies/plan/plan_output.hpp"
#include "studies/plan/plan_run.hpp"

namespace cdpr::app {

namespace {

struct RunFlags {
  std::string plan;
  std::string out;
  int threads = 0;
  bool resume = false;
  bool quiet = false;
  std::string rw_search = "columns";
  double max_memory_gib = engine::kDefaultMemoryBudget / (1024.0 * 1024 * 1024);
  std::size_t points = 0;   ///< 0: as the plan says
  std::string index_rule;   ///< empty: as the plan says
  std::size_t samples = 0;  ///< 0: as the plan says
  double rw_spacing = 0.0;  ///< 0: as the plan says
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

studies::StudyContext run_context(const RunFlags& flags, const studies::Plan& plan, std::ostream& out) {
  studies::StudyContext ctx;
  ctx.robot = studies::plan_robot(plan);
  ctx.options = studies::plan_options(plan);
  ctx.engine.threads = flags.threads;
  ctx.rw_search = studies::parse_rw_search(flags.rw_search);
  ctx.engine.resume = flags.resume;
  ctx.engine.progress = !flags.quiet && engine::Progress::stderr_is_terminal();
  ctx.out_dir = flags.out;
  ctx.log = &out;
  ctx.memory_budget = flags.max_memory_gib * 1024.0 * 1024 * 1024;
  ctx.stages = std::make_shared<engine::StageCache>(flags.out + "/.checkpoint/stages.json", flags.resume);
  engine::validate(ctx.engine);
  return ctx;
}

int run_plan_command(RunFlags& flags, const CLI::App& command, std::ostream& out) {
  flags.options.apply(command);
  studies::Plan plan = studies::load_plan_file(flags.plan);
  if (flags.points > 0) {
    for (studies::PlanResponse& r : plan.responses) r.index.points = flags.points;
  }
  if (flags.samples > 0) {
    if (!plan.design.sampling()) {
      throw std::invalid_argument(fmt::format("--samples applies to sobol, morris and lhs designs; {} is {}", flags.plan,
                                              to_string(plan.design.type)));
    }
    plan.design.samples = flags.samples;
  }
  if (!flags.index_rule.empty()) {
    const studies::IndexRule rule = studies::parse_index_rule(flags.index_rule);
    for (studies::PlanResponse& r : plan.responses) {
      if (r.kind == studies::ResponseKind::kGlobalIndex) r.index.rule = rule;
    }
  }
  if (flags.rw_spacing > 0.0) plan.rw_spacing = flags.rw_spacing;
  if (flags.out.empty()) flags.out = "out/" + plan.name;
  const studies::StudyContext ctx = run_context(flags, plan, out);
  studies::validate_plan(ctx, plan);  // a broken plan stops here, before any run
  guard_checkpoint(flags.out, file_text(flags.plan), flags.resume);
  const studies::PlanResult result = studies::run_plan(ctx, plan);
  studies::write_plan(ctx, result);
  engine::throw_if_interrupted();
  std::filesystem::remove_all(flags.out + "/.checkpoint");
  fmt::print(out, "wrote {}\n", flags.out);
  return 0;
}

}  // namespace

std::function<int(std::ostream& out)> add_run_command(CLI::App& app) {
  auto flags = std::make_shared<RunFlags>();
  CLI::App* cmd = app.add_subcommand("run", "a designed experiment from a plan file (TOML): factors, responses, effects");
  cmd->add_option("plan", flags->plan, "the plan file (see plans/*.toml)")->required();
  cmd->add_option("--out", flags->out, "output folder (default out/<plan name>)");
  cmd->add_flag("--resume", flags->resume, "go on from the checkpoint an interrupted run left in --out");
  cmd->add_flag("--quiet", flags->quiet, "no progress on stderr");
  add_rw_search_option(*cmd, &flags->rw_search);
  cmd->add_option("--index-rule", flags->index_rule,
                  "override every global index's rule: grid, surrogate or fast (= surrogate)");
  flags->options.add(*cmd, {studies::StudyOption::within("--threads", "worker threads (0: all cores)", &flags->threads, 0,
                                                         engine::kMaxThreads),
                            studies::StudyOption::above("--max-memory", "largest point set a run may hold, GiB",
                                                        &flags->max_memory_gib, 0.0, 1024.0),
                            studies::StudyOption::within("--points", "override every response's N (0: the plan's)",
                                                         &flags->points, 0),
                            studies::StudyOption::within("--rw-spacing", "override the RW_max grid spacing, m (0: the plan's)",
                                                         &flags->rw_spacing, 0.0),
                            studies::StudyOption::within("--samples", "override a sampling design's samples (0: the plan's)",
                                                         &flags->samples, 0, studies::kMaxPlanSamples)});
  return [flags, cmd](std::ostream& out) { return *cmd ? run_plan_command(*flags, *cmd, out) : -1; };
}

}  // namespace cdpr::app
