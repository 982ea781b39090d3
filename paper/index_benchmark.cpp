#include "paper/index_benchmark.hpp"

#include <fmt/format.h>
#include <fmt/ostream.h>

#include <chrono>
#include <cmath>
#include <thread>

#include "paper/cogiro_study.hpp"
#include "paper/paper_plan.hpp"
#include "paper/paper_values.hpp"
#include "core/model/parameters.hpp"
#include "studies/output/json_output.hpp"

namespace cdpr::paper {

namespace {

template <typename F>
double seconds_of(F&& f) {
  const auto start = std::chrono::steady_clock::now();
  f();
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

// Every measurement starts from nothing and writes nothing: no stage cache, no checkpoint.
studies::StudyContext measuring(const studies::StudyContext& ctx, const core::Robot& robot) {
  studies::StudyContext out = ctx.with_robot(robot);
  out.stages = nullptr;
  out.out_dir.clear();
  out.engine.resume = false;
  out.log = nullptr;
  return out;
}

struct Named {
  std::string label;
  core::Robot robot;
};

// Tests 1-8 in Table 2's order, then SR* and DR* (Table 3's pulleys).
std::vector<Named> paper_robots(const core::Robot& base) {
  const studies::RobotExperiment experiment = paper_experiment(base);
  const doe::FactorialPlan plan = experiment.plan.plan();
  std::vector<Named> out(8);
  for (std::size_t run = 0; run < plan.run_count(); ++run) {
    out[static_cast<std::size_t>(paper_test_number(plan, run) - 1)] = {experiment.run_name(run),
                                                                         experiment.configure(plan, run)};
  }
  for (core::Joint joint : {core::Joint::kSR, core::Joint::kDR}) {
    out.push_back({joint == core::Joint::kSR ? "SR* (Table 3)" : "DR* (Table 3)", paper_cdpr4(base, table().optimal_pulley(joint))});
  }
  return out;
}

// A rigid platform's robots: the same plan on the robot itself (every pulley set through
// the registry, as a plan file's factors are), then without pulleys.
std::vector<Named> rigid_plan_robots(const core::Robot& base) {
  const doe::FactorialPlan plan = paper_experiment(base).plan.plan();
  const auto set = [&base](core::Robot* robot, const char* name, const auto& value) {
    core::EvaluationOptions unused;
    core::Parameter(name, base.cable_count()).apply(value, robot, &unused);
  };
  std::vector<Named> out(8);
  for (std::size_t run = 0; run < plan.run_count(); ++run) {
    core::Robot robot = base;
    set(&robot, "pulley.joint", plan.label(run, plan.factor_index("J")));
    set(&robot, "pulley.lever_arm", plan.value(run, plan.factor_index("h")));
    set(&robot, "pulley.radius", plan.value(run, plan.factor_index("r_p")));
    core::validate(robot);
    const int test = paper_test_number(plan, run);
    out[static_cast<std::size_t>(test - 1)] = {fmt::format("test {}", test), robot};
  }
  core::Robot none = base;
  set(&none, "pulley.joint", std::string("none"));
  out.push_back({"none", none});
  return out;
}

std::vector<Named> bench_robots(const core::Robot& base) {
  return base.rigid_platform() ? rigid_plan_robots(base) : paper_robots(base);
}

RwMaxCase measure_rw_max(const studies::StudyContext& ctx, const Named& robot, double spacing) {
  RwMaxCase c;
  c.label = robot.label;
  const studies::StudyContext run = measuring(ctx, robot.robot);
  const studies::WorkspaceSettings every_node{spacing, core::BoxShape::kFree, studies::RwSearch::kExhaustive};
  const studies::WorkspaceSettings columns{spacing, core::BoxShape::kFree, studies::RwSearch::kColumns};
  c.exhaustive_seconds = seconds_of([&] { c.exhaustive = studies::compute_workspace(run, every_node, "bench_rw_max"); });
  if (studies::every_cable_equilibrium(run)) {  // the column search solves every node too: no second run
    c.columns = c.exhaustive;
    c.columns_seconds = c.exhaustive_seconds;
    return c;
  }
  c.columns_seconds = seconds_of([&] { c.columns = studies::compute_workspace(run, columns, "bench_rw_max"); });
  return c;
}

TimedIndex timed_index(const studies::StudyContext& ctx, const core::AxisBox& box, const studies::IndexSettings& s) {
  TimedIndex t;
  t.seconds = seconds_of([&] { t.index = studies::global_index(ctx, box, s, "bench_index"); });
  return t;
}

ReferenceIndex reference_index(const studies::StudyContext& ctx, const core::AxisBox& box, const BenchmarkSettings& s) {
  studies::IndexSettings rule = s.fast;
  rule.cells = s.reference_cells;
  ReferenceIndex r;
  studies::GlobalIndex previous = studies::global_index(ctx, box, rule, "bench_reference");
  while (2 * rule.cells <= studies::kMaxIndexCells) {
    rule.cells *= 2;
    const studies::GlobalIndex g = studies::global_index(ctx, box, rule, "bench_reference");
    r.index = g.index;
    r.orientation_index = g.orientation_index;
    r.cells = rule.cells;
    r.change = std::abs(g.index - previous.index);
    r.orientation_change = std::abs(g.orientation_index - previous.orientation_index);
    r.set_solves = g.set_solves;
    previous = g;
    r.converged = r.change < s.reference_tolerance &&
                  (!ctx.robot.rigid_platform() || r.orientation_change < s.reference_orientation_tolerance);
    if (r.converged) break;
  }
  return r;
}

}  // namespace

bool RwMaxCase::same_box() const {
  if (exhaustive.rw_max.has_value() != columns.rw_max.has_value()) return false;
  return !exhaustive.rw_max ||
         (exhaustive.rw_max->min == columns.rw_max->min && exhaustive.rw_max->max == columns.rw_max->max);
}

void validate(const BenchmarkSettings& s) {
  studies::validate(studies::IndexSettings{studies::IndexRule::kGrid, s.grid_points});
  studies::IndexSettings fast = s.fast;
  if (fast.cells == 0) fast.cells = studies::kFastIndexCells;  // K = 0: the studies' own, checked as such
  studies::validate(fast);
  if (s.reference_cells < 2 || s.reference_cells % 2 != 0 || 2 * s.reference_cells > studies::kMaxIndexCells) {
    throw std::invalid_argument(fmt::format("--reference-cells = {} must be even, from 2 to {}", s.reference_cells,
                                            studies::kMaxIndexCells / 2));
  }
  if (!(s.reference_tolerance > 0.0)) {
    throw std::invalid_argument(fmt::format("--tolerance = {} m must be > 0", s.reference_tolerance));
  }
  if (!(s.reference_orientation_tolerance > 0.0)) {
    throw std::invalid_argument(fmt::format("--orientation-tolerance = {} rad must be > 0", s.reference_orientation_tolerance));
  }
  if (s.robots > 10) throw std::invalid_argument(fmt::format("--robots = {} must be from 0 (all) to 10", s.robots));
  if (!(s.rw_spacing >= 0.0)) throw std::invalid_argument(fmt::format("--rw-spacing = {} m must be >= 0", s.rw_spacing));
}

int fast_index_cells(const studies::StudyContext& ctx, int cells) {
  if (cells != 0) return cells;
  return studies::every_cable_equilibrium(ctx) ? studies::kEveryCableFastIndexCells : studies::kFastIndexCells;
}

double rw_spacing_of(const core::Robot& robot, double spacing) {
  if (spacing > 0.0) return spacing;
  return robot.rigid_platform() ? kRigidRwSpacing : kPointMassRwSpacing;
}

Benchmark run_benchmark(const studies::StudyContext& ctx, const BenchmarkSettings& given) {
  validate(given);
  BenchmarkSettings settings = given;
  settings.rw_spacing = rw_spacing_of(ctx.robot, given.rw_spacing);
  settings.fast.cells = fast_index_cells(ctx, given.fast.cells);
  studies::validate(ctx, studies::WorkspaceSettings{settings.rw_spacing});
  Benchmark b;
  b.settings = settings;
  b.every_cable = studies::every_cable_equilibrium(ctx);
  b.threads = ctx.engine.threads > 0 ? ctx.engine.threads : static_cast<int>(std::thread::hardware_concurrency());
  const std::vector<Named> robots = bench_robots(ctx.robot);
  if (settings.robots > robots.size()) {
    throw std::invalid_argument(fmt::format("--robots = {} must be at most {} for {}", settings.robots, robots.size(), ctx.robot.name));
  }
  const std::size_t benched = settings.robots == 0 ? robots.size() : settings.robots;
  for (std::size_t t = 0; t < 8; ++t) {
    b.rw_max.push_back(measure_rw_max(ctx, robots[t], settings.rw_spacing));
    // RW_C from every node's boxes: the column search assumes each column's feasible nodes
    // are one run, which a rigid platform or every cable need not keep.
    const studies::Workspace& ws = b.rw_max.back().exhaustive;
    if (!ws.rw_max) throw std::invalid_argument(robots[t].label + " has no feasible box");
    b.rw_c = t == 0 ? *ws.rw_max : core::intersect(b.rw_c, *ws.rw_max);
  }
  // A rigid platform's RW_max can fail to meet (holes in its workspace): RW_C is then the
  // study's, the largest box feasible for every test (cdpr study cogiro). It solves the
  // nodes again: a benchmark, not a hot path.
  if (ctx.robot.rigid_platform()) {
    studies::ExperimentResult plan;
    const core::Robot& base = ctx.robot;
    studies::common_feasible_workspace(
        measuring(ctx, base), paper_experiment_on([&base](const core::PulleyDesign& p) { return cogiro_with(base, p); }),
        {settings.rw_spacing, core::BoxShape::kFree, studies::RwSearch::kExhaustive}, &plan);
    b.rw_c = plan.rw_c;
  }
  for (std::size_t r = 0; r < benched; ++r) {
    const studies::StudyContext run = measuring(ctx, robots[r].robot);
    IndexCase c;
    c.label = robots[r].label;
    c.grid = timed_index(run, b.rw_c, {studies::IndexRule::kGrid, settings.grid_points});
    c.fast = timed_index(run, b.rw_c, settings.fast);
    c.reference = reference_index(run, b.rw_c, settings);
    b.index.push_back(c);
  }
  return b;
}

namespace {

nlohmann::json timed_json(const TimedIndex& t) {
  return {{"index", t.index.index}, {"estimated_error", t.index.error}, {"solves", t.index.solves},
          {"set_solves", t.index.set_solves}, {"seconds", t.seconds}};
}

double ratio(double a, double b) { return b > 0.0 ? a / b : 0.0; }

// A rigid platform's orientation index by the three rules, rad.
nlohmann::json orientation_json(const IndexCase& c) {
  return {{"reference", c.reference.orientation_index},
          {"reference_last_change", c.reference.orientation_change},
          {"grid", c.grid.index.orientation_index},
          {"fast", c.fast.index.orientation_index},
          {"fast_estimated_error", c.fast.index.orientation_index_error},
          {"grid_minus_reference", c.grid.index.orientation_index - c.reference.orientation_index},
          {"fast_minus_reference", c.fast.index.orientation_index - c.reference.orientation_index}};
}

// A rigid platform's benchmark has orientation indices.
bool has_orientation(const Benchmark& b) {
  return !b.index.empty() && std::isfinite(b.index.front().reference.orientation_index);
}

void print_orientation(std::ostream& out, const Benchmark& b) {
  if (!has_orientation(b)) return;
  fmt::print(out, "\nOrientation index over RW_C, mrad\n");
  fmt::print(out, "{:<14} {:>9} {:>9} {:>8} {:>9} {:>8} {:>8}\n", "robot", "reference", "grid", "-ref", "fast", "-ref",
             "est.err");
  for (const IndexCase& c : b.index) {
    fmt::print(out, "{:<14} {:>9.4f} {:>9.4f} {:>+8.4f} {:>9.4f} {:>+8.4f} {:>8.4f}\n", c.label, 1e3 * c.reference.orientation_index,
               1e3 * c.grid.index.orientation_index, 1e3 * (c.grid.index.orientation_index - c.reference.orientation_index),
               1e3 * c.fast.index.orientation_index, 1e3 * (c.fast.index.orientation_index - c.reference.orientation_index),
               1e3 * c.fast.index.orientation_index_error);
  }
}

}  // namespace

nlohmann::json benchmark_json(const Benchmark& b) {
  nlohmann::json rw = nlohmann::json::array(), index = nlohmann::json::array();
  for (const RwMaxCase& c : b.rw_max) {
    rw.push_back({{"robot", c.label}, {"same_box", c.same_box()}, {"rw_max", studies::box_json(c.columns.rw_max)},
                  {"exhaustive_solves", c.exhaustive.solves}, {"columns_solves", c.columns.solves},
                  {"solves_ratio", ratio(static_cast<double>(c.columns.solves), static_cast<double>(c.exhaustive.solves))},
                  {"exhaustive_seconds", c.exhaustive_seconds}, {"columns_seconds", c.columns_seconds}});
  }
  for (const IndexCase& c : b.index) {
    index.push_back({{"robot", c.label}, {"grid", timed_json(c.grid)}, {"fast", timed_json(c.fast)},
                     {"reference", {{"index", c.reference.index}, {"cells", c.reference.cells},
                                    {"last_change", c.reference.change}, {"converged", c.reference.converged}}},
                     {"grid_minus_reference", c.grid.index.index - c.reference.index},
                     {"fast_minus_reference", c.fast.index.index - c.reference.index},
                     {"solves_ratio", ratio(static_cast<double>(c.fast.index.solves), static_cast<double>(c.grid.index.solves))}});
    if (std::isfinite(c.reference.orientation_index)) index.back()["orientation"] = orientation_json(c);
  }
  return {{"benchmark", "index"},
          {"threads", b.threads},
          {"settings", {{"grid_points", b.settings.grid_points}, {"fast", studies::describe(b.settings.fast, b.every_cable)},
                        {"reference_cells", b.settings.reference_cells}, {"reference_tolerance", b.settings.reference_tolerance},
                        {"reference_orientation_tolerance", b.settings.reference_orientation_tolerance},
                        {"rw_spacing", b.settings.rw_spacing}}},
          {"rw_c", studies::box_json(b.rw_c)},
          {"rw_max", rw},
          {"index", index}};
}

void print_benchmark(std::ostream& out, const Benchmark& b) {
  fmt::print(out, "RW_max at {} m, {} threads: every node vs the column search\n", b.settings.rw_spacing, b.threads);
  fmt::print(out, "{:<10} {:>10} {:>8} {:>8} {:>9} {:>8} {:>8}  {}\n", "robot", "solves", "s", "columns", "ratio", "s",
             "speed-up", "box");
  for (const RwMaxCase& c : b.rw_max) {
    fmt::print(out, "{:<10} {:>10} {:>8.2f} {:>8} {:>9.4f} {:>8.2f} {:>7.1f}x  {}\n", c.label, c.exhaustive.solves,
               c.exhaustive_seconds, c.columns.solves,
               ratio(static_cast<double>(c.columns.solves), static_cast<double>(c.exhaustive.solves)), c.columns_seconds,
               ratio(c.exhaustive_seconds, c.columns_seconds), c.same_box() ? "same" : "DIFFERENT");
  }
  if (!b.rw_max.empty() && b.rw_max.front().columns.search == studies::RwSearch::kExhaustive) {
    fmt::print(out, "(every cable in the equilibrium: the column search solves every node, its premise unproven)\n");
  }
  fmt::print(out, "\nGlobal index over RW_C ({:.2f} m^3), mm: the grid ({}), {}, and the reference\n", b.rw_c.volume(),
             studies::describe({studies::IndexRule::kGrid, b.settings.grid_points}), studies::describe(b.settings.fast, b.every_cable));
  fmt::print(out, "{:<14} {:>9} {:>8} {:>9} {:>8} {:>8} {:>9} {:>8} {:>8} {:>9}\n", "robot", "reference", "K", "grid",
             "-ref", "fast", "-ref", "est.err", "solves", "ratio");
  for (const IndexCase& c : b.index) {
    fmt::print(out, "{:<14} {:>9.3f} {:>7}{} {:>9.3f} {:>+8.3f} {:>9.3f} {:>+8.3f} {:>8.3f} {:>8} {:>9.4f}\n", c.label,
               1e3 * c.reference.index, c.reference.cells, c.reference.converged ? " " : "!", 1e3 * c.grid.index.index,
               1e3 * (c.grid.index.index - c.reference.index), 1e3 * c.fast.index.index,
               1e3 * (c.fast.index.index - c.reference.index), 1e3 * c.fast.index.error, c.fast.index.solves,
               ratio(static_cast<double>(c.fast.index.solves), static_cast<double>(c.grid.index.solves)));
  }
  double grid_s = 0.0, fast_s = 0.0;
  for (const IndexCase& c : b.index) grid_s += c.grid.seconds, fast_s += c.fast.seconds;
  fmt::print(out, "index time: grid {:.1f} s, fast {:.1f} s ({:.0f}x); ratio = fast solves / grid solves; "
                  "! = reference not settled below {:g} mm{}\n",
             grid_s, fast_s, ratio(grid_s, fast_s), 1e3 * b.settings.reference_tolerance,
             has_orientation(b) ? fmt::format(" and {:g} mrad", 1e3 * b.settings.reference_orientation_tolerance) : "");
  print_orientation(out, b);
}

}  // namespace cdpr::paper
