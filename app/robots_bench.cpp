#include "app/robots_bench.hpp"

#include <fmt/format.h>
#include <fmt/ostream.h>

#include <chrono>
#include <limits>
#include <memory>
#include <nlohmann/json.hpp>

#include "app/bench_clock.hpp"
#include "core/equilibrium/equilibrium_model.hpp"
#include "core/robot/caspr_import.hpp"
#include "core/robot/random_points.hpp"

namespace cdpr::app {

namespace {

struct RobotsBenchFlags {
  std::string caspr = "examples/caspr";
  int points = 200;
  std::uint64_t seed = 1;
  double min_seconds = 0.5;
  bool json = false;
};

using Clock = std::chrono::steady_clock;

struct SolveTiming {
  std::string robot, controller;
  double us_per_command = std::numeric_limits<double>::infinity();  ///< the controller's planning and the solve
  double us_per_solve = std::numeric_limits<double>::infinity();    ///< the solve of the planned lengths alone
  double mean_iterations = 0.0;
  int solved = 0, planned = 0, poses = 0;  ///< equilibria reached (residual < 1e-6), poses the controller planned
};

// The fastest of five rounds over every command, each round at least `seconds` / 5.
double fastest_us(const core::EquilibriumModel& model, const std::vector<core::Command>& commands, double seconds) {
  double best = std::numeric_limits<double>::infinity(), sink = 0.0;
  for (int round = 0; round < 5; ++round) {
    const double ns = ns_per_item(seconds / 5, [&] {
      for (const core::Command& c : commands) sink += model.solve(c).p.z();
      return commands.size();
    });
    best = std::min(best, ns * 1e-3 + 0.0 * sink);
  }
  return best;
}

// The poses the controller plans, timed with their planning and, their lengths given, without.
SolveTiming time_solves(const core::EquilibriumModel& model, const RobotsBenchFlags& f) {
  SolveTiming t{model.robot().name, core::to_string(model.options().model.controller)};
  std::vector<core::Command> desired, given;
  for (const core::Vec3& p : core::random_frame_points(model.robot(), static_cast<std::size_t>(f.points), f.seed)) {
    ++t.poses;
    const std::optional<std::vector<double>> lengths = model.controller_lengths(p, model.desired_rotation());
    if (!lengths) continue;
    desired.emplace_back(p);
    given.emplace_back(p, *lengths);
    const core::Equilibrium e = model.solve(desired.back());
    t.mean_iterations += e.iterations;
    t.solved += e.residual < 1e-6;
  }
  t.planned = static_cast<int>(desired.size());
  t.mean_iterations /= std::max(1.0, static_cast<double>(desired.size()));
  t.us_per_command = fastest_us(model, desired, f.min_seconds);
  t.us_per_solve = fastest_us(model, given, f.min_seconds);
  return t;
}

double import_ms(const RobotsBenchFlags& f) {
  const std::string bodies = f.caspr + "/IPAnema_2_bodies.xml", cables = f.caspr + "/IPAnema_2_cables.xml";
  double best = std::numeric_limits<double>::infinity();
  for (int i = 0; i < 20; ++i) {
    const auto start = Clock::now();
    const core::Robot r = core::import_caspr_files(bodies, cables, {});
    best = std::min(best, std::chrono::duration<double>(Clock::now() - start).count() * 1e3 + 0.0 * r.platform_mass);
  }
  return best;
}

int run_robots_bench(const RobotsBenchFlags& f, std::ostream& out) {
  const core::Robot ipanema = core::import_caspr_files(f.caspr + "/IPAnema_2_bodies.xml", f.caspr + "/IPAnema_2_cables.xml", {});
  core::EvaluationOptions pretensioned;
  pretensioned.model.controller = core::Controller::kPretensioned;
  pretensioned.model.min_tension = 20.0;
  const SolveTiming fully = time_solves(core::EquilibriumModel(ipanema, pretensioned), f);
  const SolveTiming suspended = time_solves(core::EquilibriumModel(core::preset_robot("cogiro"), {}), f);
  const double ms = import_ms(f);
  const double ratio = fully.us_per_solve / suspended.us_per_solve;
  const double command_ratio = fully.us_per_command / suspended.us_per_command;
  if (f.json) {
    const auto row = [](const SolveTiming& t) {
      return nlohmann::json{{"robot", t.robot}, {"controller", t.controller}, {"us_per_command", t.us_per_command},
                            {"us_per_solve", t.us_per_solve}, {"mean_iterations", t.mean_iterations},
                            {"solved", t.solved}, {"planned", t.planned}, {"poses", t.poses}};
    };
    out << nlohmann::json{{"fully_constrained", row(fully)}, {"suspended", row(suspended)},
                          {"solve_fully_over_suspended", ratio}, {"command_fully_over_suspended", command_ratio},
                          {"caspr_import_ms", ms}}.dump(2)
        << '\n';
    return 0;
  }
  fmt::print(out, "{} random poses of each frame (seed {}), SR pulleys (h = 100 mm, r_p = 66.5 mm), 1 thread\n", f.points, f.seed);
  fmt::print(out, "{:<28} {:<13} {:>12} {:>12} {:>11} {:>16}\n", "robot", "controller", "us/solve", "us/command", "iterations",
             "solved/planned/poses");
  for (const SolveTiming* t : {&fully, &suspended}) {
    fmt::print(out, "{:<28} {:<13} {:12.1f} {:12.1f} {:11.1f} {:>8}/{}/{}\n", t->robot, t->controller, t->us_per_solve,
               t->us_per_command, t->mean_iterations, t->solved, t->planned, t->poses);
  }
  fmt::print(out, "fully constrained / suspended: solve {:.2f}, command (with the controller's planning) {:.2f}\n"
                  "CASPR import of IPAnema 2: {:.2f} ms\n", ratio, command_ratio, ms);
  return 0;
}

}  // namespace

std::function<int(std::ostream& out)> add_robots_bench(CLI::App& bench) {
  auto flags = std::make_shared<RobotsBenchFlags>();
  CLI::App* cmd = bench.add_subcommand(
      "robots", "a fully constrained robot's solve (CASPR's IPAnema 2, pretensioned) against a suspended one of as many "
                "cables (CoGiRo), and the time of a CASPR import, in one run");
  cmd->add_option("--caspr", flags->caspr, "folder of CASPR's models (default examples/caspr)");
  cmd->add_option("--points", flags->points, "random poses per robot (default 200)")->check(CLI::Range(1, 100000));
  cmd->add_option("--seed", flags->seed, "seed of the poses");
  cmd->add_option("--min-seconds", flags->min_seconds, "time per measurement, s (default 0.5)")->check(CLI::Range(0.01, 600.0));
  cmd->add_flag("--json", flags->json, "machine-readable output");
  return [cmd, flags](std::ostream& out) { return cmd->parsed() ? run_robots_bench(*flags, out) : -1; };
}

}  // namespace cdpr::app
