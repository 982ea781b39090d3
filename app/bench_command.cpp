#include "app/bench_command.hpp"

#include <fmt/format.h>
#include <fmt/ostream.h>

#include <memory>
#include <nlohmann/json.hpp>

#include "core/every_cable/every_cable_equilibrium.hpp"
#include "core/robot/random_points.hpp"
#include "app/model_flags.hpp"
#include "app/calibration_bench.hpp"
#include "app/catenary_bench.hpp"
#include "app/rigid_bench.hpp"
#include "app/robots_bench.hpp"
#include "app/volume_bench.hpp"
#include "app/batch_bench.hpp"
#include "app/bench_clock.hpp"
#include "app/warm_start_bench.hpp"
#include "app/study_options.hpp"
#include "paper/index_benchmark.hpp"

namespace cdpr::app {

namespace {

struct BenchFlags {
  ModelFlags model;
  int points = 2000;
  std::size_t seed = 1;
  double min_seconds = 0.5;
  bool json = false;
  StudyOptions options;  ///< the numbers above, checked before any work
};

/// Longest time per measurement accepted, s.
constexpr double kMaxMeasurementSeconds = 60.0;

struct Case {
  core::DegmProblem problem;
  core::Vec3 p_des;
};

// Runs `body` over every case, repeating until at least `min_seconds` have passed;
// returns nanoseconds per case.
template <typename Body>
double time_per_case(const std::vector<Case>& cases, double min_seconds, Body body) {
  return ns_per_item(min_seconds, [&] {
    for (const Case& c : cases) body(c);
    return cases.size();
  });
}

// Every (p_des, set) pair the default solver solves feasibly, at seeded random points.
std::vector<Case> feasible_cases(const core::Robot& robot, const core::EvaluationOptions& options, const BenchFlags& flags) {
  std::vector<Case> cases;
  for (const core::Vec3& p : core::random_frame_points(robot, flags.points, flags.seed)) {
    for (const core::CableSet& set : core::candidate_sets(robot, p)) {
      const core::SetResult r = core::evaluate_set(robot, set, p, p, options);
      if (r.feasible()) cases.push_back({core::make_degm_problem(robot, set, p, options.model), p});
    }
  }
  if (cases.empty()) throw std::invalid_argument("bench: no feasible (point, set) pair to time");
  return cases;
}

struct Timings {
  double igm_ns = 0.0, newton_ns = 0.0, paper_ns = 0.0;
  double sink = 0.0;  ///< keeps the timed work from being optimised away
};

Timings time_solvers(const std::vector<Case>& cases, const core::SolverOptions& newton,
                     const core::SolverOptions& paper, double min_seconds) {
  Timings t;
  t.igm_ns = time_per_case(cases, min_seconds, [&](const Case& c) {
    for (int k = 0; k < 3; ++k) {
      t.sink += core::cable_geometry<double>(c.problem.mounts[k], c.problem.pulleys[k], c.p_des,
                                             c.problem.exact_dr)
                    .L_TE;
    }
  });
  t.newton_ns = time_per_case(cases, min_seconds, [&](const Case& c) { t.sink += core::solve_degm(c.problem, c.p_des, newton).p.z(); });
  t.paper_ns = time_per_case(cases, min_seconds, [&](const Case& c) { t.sink += core::solve_degm(c.problem, c.p_des, paper).p.z(); });
  return t;
}

// Whole desired poses: the paper's model (every candidate set solved, the best kept) against
// the all-cable equilibrium by each of its methods, on the same random points; 0 when the
// cables are rigid (and for the energy, with the bisector DR it does not apply to).
struct PointTimings {
  double best3_ns = 0.0, all_cables_ns = 0.0, jets_ns = 0.0, energy_ns = 0.0;
  double sink = 0.0;
};

PointTimings time_points(const core::Robot& robot, const core::EvaluationOptions& options, const BenchFlags& flags) {
  std::vector<Case> points;
  for (const core::Vec3& p : core::random_frame_points(robot, flags.points, flags.seed)) points.push_back({{}, p});
  PointTimings t;
  t.best3_ns = time_per_case(points, flags.min_seconds, [&](const Case& c) {
    const core::PointResult r = core::evaluate_point(robot, c.p_des, options);
    t.sink += r.feasible() ? r.chosen().error : 0.0;
  });
  const auto time_method = [&](core::EveryCableMethod method) {
    return time_per_case(points, flags.min_seconds,
                         [&](const Case& c) { t.sink += core::solve_every_cable(robot, c.p_des, options, method).error; });
  };
  if (options.model.elastic) {
    t.all_cables_ns = time_method(core::EveryCableMethod::kForceBalance);
    t.jets_ns = time_method(core::EveryCableMethod::kForceBalanceJets);
  }
  if (core::energy_is_equilibrium(robot, options.model)) t.energy_ns = time_method(core::EveryCableMethod::kEnergy);
  return t;
}

// How often each all-cable method reaches a feasible equilibrium (force residual <= 1e-7 N),
// and how far its pose is from the default's where both do.
struct MethodAgreement {
  int points = 0, force_balance_feasible = 0, jets_feasible = 0, energy_feasible = 0;
  double max_jets_gap = 0.0, max_energy_gap = 0.0;
  double force_balance_iterations = 0.0, energy_iterations = 0.0;
};

MethodAgreement compare_all_cable_methods(const core::Robot& robot, const core::EvaluationOptions& options,
                                          const BenchFlags& flags) {
  MethodAgreement a;
  if (!options.model.elastic) return a;
  const bool energy = core::energy_is_equilibrium(robot, options.model);
  for (const core::Vec3& p : core::random_frame_points(robot, flags.points, flags.seed)) {
    const core::EveryCableResult lm = core::solve_every_cable(robot, p, options);
    const core::EveryCableResult jets = core::solve_every_cable(robot, p, options, core::EveryCableMethod::kForceBalanceJets);
    ++a.points;
    a.force_balance_feasible += lm.feasible();
    a.jets_feasible += jets.feasible();
    a.force_balance_iterations += lm.iterations;
    if (lm.feasible() && jets.feasible()) a.max_jets_gap = std::max(a.max_jets_gap, (lm.p - jets.p).norm());
    if (!energy) continue;
    const core::EveryCableResult e = core::solve_every_cable(robot, p, options, core::EveryCableMethod::kEnergy);
    a.energy_feasible += e.feasible();
    a.energy_iterations += e.iterations;
    if (lm.feasible() && e.feasible()) a.max_energy_gap = std::max(a.max_energy_gap, (lm.p - e.p).norm());
  }
  a.force_balance_iterations /= a.points;
  a.energy_iterations /= a.points;
  return a;
}

// Same answer? Largest distance between the two solvers' poses, and their work.
struct Agreement {
  double max_gap = 0.0, newton_iterations = 0.0, paper_steps = 0.0;
  int paper_failures = 0;
};

Agreement compare_solvers(const std::vector<Case>& cases, const core::SolverOptions& newton,
                          const core::SolverOptions& paper) {
  Agreement a;
  for (const Case& c : cases) {
    const core::DegmSolution x = core::solve_degm(c.problem, c.p_des, newton);
    const core::DegmSolution y = core::solve_degm(c.problem, c.p_des, paper);
    if (y.converged) {
      a.max_gap = std::max(a.max_gap, (x.p - y.p).norm());
    } else {
      ++a.paper_failures;
    }
    a.newton_iterations += x.iterations;
    a.paper_steps += y.iterations;
  }
  a.newton_iterations /= static_cast<double>(cases.size());
  a.paper_steps /= static_cast<double>(cases.size());
  return a;
}

nlohmann::json all_cables_json(const PointTimings& t, const MethodAgreement& m) {
  const auto ratio = [](double a, double b) { return b > 0.0 ? nlohmann::json(a / b) : nlohmann::json(nullptr); };
  return {{"points", m.points},
          {"force_balance", {{"ns", t.all_cables_ns}, {"feasible", m.force_balance_feasible},
                             {"mean_iterations", m.force_balance_iterations}}},
          {"force_balance_jets", {{"ns", t.jets_ns}, {"feasible", m.jets_feasible}, {"max_pose_gap_m", m.max_jets_gap},
                                  {"over_force_balance", ratio(t.jets_ns, t.all_cables_ns)}}},
          {"energy", {{"ns", t.energy_ns}, {"feasible", m.energy_feasible}, {"max_pose_gap_m", m.max_energy_gap},
                      {"mean_iterations", m.energy_iterations}, {"over_force_balance", ratio(t.energy_ns, t.all_cables_ns)}}}};
}

void print_json(std::ostream& out, const BenchFlags& flags, const core::Robot& robot, std::size_t cases,
                const Timings& t, const Agreement& a, const PointTimings& points, const MethodAgreement& methods,
                const WarmStartBench& warm) {
  const nlohmann::json doc = {{"igm_e_ns", t.igm_ns},
                              {"warm_starts", warm_start_bench_json(warm)},
                              {"point_best3_ns", points.best3_ns},
                              {"point_all_cables_ns", points.all_cables_ns},
                              {"all_cables_over_best3", points.all_cables_ns / points.best3_ns},
                              {"all_cables_methods", all_cables_json(points, methods)},
                              {"solve_newton_ns", t.newton_ns},
                              {"solve_paper_ns", t.paper_ns},
                              {"newton_over_igm_e", t.newton_ns / t.igm_ns},
                              {"paper_over_newton", t.paper_ns / t.newton_ns},
                              {"threads", 1},
                              {"points", flags.points},
                              {"cases", cases},
                              {"seed", flags.seed},
                              {"robot", robot.name},
                              {"joint", core::to_string(robot.pulley.joint)},
                              {"newton_mean_iterations", a.newton_iterations},
                              {"paper_mean_steps", a.paper_steps},
                              {"max_pose_gap_m", a.max_gap},
                              {"paper_failures", a.paper_failures},
                              {"checksum", t.sink + points.sink}};
  out << doc.dump(2) << '\n';
}

void print_all_cable_methods(std::ostream& out, const PointTimings& t, const MethodAgreement& m, bool exact_dr) {
  if (m.points == 0) return;
  const std::string name = fmt::format("force balance (LM, {})", exact_dr ? "Jets, exact DR" : "analytic J");
  fmt::print(out, "all cables, {:<36} {:8.1f} us  feasible {}/{}  ({:.1f} iterations)\n", name, t.all_cables_ns * 1e-3, m.force_balance_feasible, m.points,
             m.force_balance_iterations);
  fmt::print(out, "all cables, {:<36} {:8.1f} us  feasible {}/{}  = {:.2f} x analytic, "
             "largest pose gap {:.1e} m\n",
             "force balance (LM, Jets)", t.jets_ns * 1e-3, m.jets_feasible, m.points, t.jets_ns / t.all_cables_ns, m.max_jets_gap);
  if (t.energy_ns <= 0.0) {
    fmt::print(out, "all cables, potential energy: not the equilibrium with the bisector DR (try --exact-dr)\n");
    return;
  }
  fmt::print(out, "all cables, {:<36} {:8.1f} us  feasible {}/{}  = {:.2f} x analytic, "
             "largest pose gap {:.1e} m  ({:.1f} iterations)\n",
             "potential energy (BFGS)", t.energy_ns * 1e-3, m.energy_feasible, m.points, t.energy_ns / t.all_cables_ns, m.max_energy_gap,
             m.energy_iterations);
}

void print_text(std::ostream& out, const BenchFlags& flags, std::size_t cases, const Timings& t, const Agreement& a,
                double epsilon_p, const PointTimings& points) {
  fmt::print(out, "{} random points (seed {}), {} feasible (point, set) pairs, 1 thread\n", flags.points, flags.seed, cases);
  fmt::print(out, "IGM_E, 3 cables     {:10.1f} ns\n", t.igm_ns);
  fmt::print(out, "solve, newton       {:10.1f} ns  = {:.2f} IGM_E  ({:.2f} iterations)\n", t.newton_ns,
             t.newton_ns / t.igm_ns, a.newton_iterations);
  fmt::print(out, "solve, paper        {:10.1f} ns  = {:.2f} x newton  ({:.1f} geometric steps)\n", t.paper_ns,
             t.paper_ns / t.newton_ns, a.paper_steps);
  fmt::print(out, "largest |p_newton - p_paper| = {:.2e} m (paper eps_P = {:g} m); the paper's "
             "scheme failed on {} of {} pairs\n",
             a.max_gap, epsilon_p, a.paper_failures, cases);
  fmt::print(out, "per desired pose: best3 (every candidate set) {:.1f} us, all cables {:.1f} us = {:.2f} x best3\n",
             points.best3_ns * 1e-3, points.all_cables_ns * 1e-3, points.all_cables_ns / points.best3_ns);
}

int run_bench(const BenchFlags& flags, std::ostream& out) {
  const core::Robot robot = flags.model.robot_model();
  const core::EvaluationOptions options = flags.model.evaluation_options();
  if (options.model.cable_shape == core::CableShape::kCatenary) {
    return run_catenary_bench(robot, options, {flags.points, flags.seed, flags.min_seconds, flags.json}, out);
  }
  if (robot.rigid_platform()) {
    return run_rigid_bench(robot, options, {flags.points, flags.seed, flags.min_seconds, flags.json}, out);
  }
  const std::vector<Case> cases = feasible_cases(robot, options, flags);
  core::SolverOptions newton = options.solver, paper = options.solver;
  newton.kind = core::SolverKind::kNewton;
  paper.kind = core::SolverKind::kPaper;
  const Timings timings = time_solvers(cases, newton, paper, flags.min_seconds);
  const Agreement agreement = compare_solvers(cases, newton, paper);
  const PointTimings points = time_points(robot, options, flags);
  const MethodAgreement methods = compare_all_cable_methods(robot, options, flags);
  constexpr double kWarmSpacing = 0.1;  // m: the cells of the volume study at --quick
  const WarmStartBench warm = run_warm_start_bench(robot, options, kWarmSpacing);
  if (flags.json) {
    print_json(out, flags, robot, cases.size(), timings, agreement, points, methods, warm);
  } else {
    fmt::print(out, "{}\n", describe(robot, options));
    print_text(out, flags, cases.size(), timings, agreement, paper.epsilon_p, points);
    print_all_cable_methods(out, points, methods,
                            options.model.exact_dr && core::has_exact_equilibrium(robot));
    print_warm_start_bench(out, warm, kWarmSpacing);
  }
  return 0;
}

// `cdpr bench index`: RW_max and the global index by today's and the fast methods.
struct IndexBenchFlags {
  ModelFlags model;
  paper::BenchmarkSettings settings;
  int threads = 0;
  bool json = false;
  StudyOptions options;
};

void add_index_bench(CLI::App& bench, const std::shared_ptr<IndexBenchFlags>& flags) {
  CLI::App* cmd = bench.add_subcommand(
      "index", "RW_max (every node vs the column search) and the global index (grid vs fast vs a converged "
               "reference) on Table 2's tests, SR* and DR* (a rigid platform: the same plan on it, and no pulleys): "
               "solves, times and their ratios, in one run");
  flags->model.defaults.strict = true;  // the paper study's convention (docs/conventions.md); not a rigid platform's
  flags->model.add_to(*cmd);
  paper::BenchmarkSettings& s = flags->settings;
  flags->options.add(*cmd, {studies::StudyOption::within("--points", "nodes of the grid index", &s.grid_points, 8),
                            studies::StudyOption::within("--index-cells",
                                                         "K of the fast rule (even; 0: 6, or 8 where every cable is in "
                                                         "the equilibrium, as study cogiro: a lattice rule of "
                                                         "(2K+1)^3 - 1 points)",
                                                         &s.fast.cells, 0, studies::kMaxIndexCells),
                            studies::StudyOption::within("--index-samples", "quasi-random points per cell of the fast rule (not where every cable is in the equilibrium)",
                                                         &s.fast.samples, 1, studies::kMaxIndexSamples),
                            studies::StudyOption::within("--reference-cells", "first K of the reference (doubled until it settles)",
                                                         &s.reference_cells, 2, studies::kMaxIndexCells / 2),
                            studies::StudyOption::above("--tolerance", "the reference settles when it changes by less, m",
                                                        &s.reference_tolerance, 0.0, 1.0),
                            studies::StudyOption::above("--orientation-tolerance",
                                                        "a rigid platform's reference settles when its orientation index "
                                                        "changes by less, rad",
                                                        &s.reference_orientation_tolerance, 0.0, 1.0),
                            studies::StudyOption::within("--rw-spacing", "grid spacing of RW_max, m (0: 0.05, rigid platforms 0.2)",
                                                         &s.rw_spacing, 0.0, 5.0),
                            studies::StudyOption::within("--robots",
                                                         "how many of tests 1-8, SR*, DR* (rigid platforms: tests 1-8, none); "
                                                         "0: all",
                                                         &s.robots, 0, 10),
                            studies::StudyOption::within("--threads", "worker threads (0: all cores)", &flags->threads, 0,
                                                         engine::kMaxThreads)});
  cmd->add_flag("--json", flags->json, "machine-readable output");
}

int run_index_bench(const IndexBenchFlags& flags, std::ostream& out) {
  studies::ContextSettings s;
  s.robot = flags.model.robot_model();
  ModelFlags model = flags.model;
  // A rigid platform on eight cables often has a slack one: strict mode (every tension > 0)
  // is the paper's convention for its three-cable sets, not the rigid-platform studies'.
  if (s.robot.rigid_platform()) model.defaults.strict = false;
  s.options = model.evaluation_options();
  s.threads = flags.threads;
  const studies::StudyContext ctx = studies::make_context(s);
  const paper::Benchmark b = paper::run_benchmark(ctx, flags.settings);
  if (flags.json) {
    out << paper::benchmark_json(b).dump(2) << '\n';
  } else {
    paper::print_benchmark(out, b);
  }
  return 0;
}

}  // namespace

std::function<int(std::ostream& out)> add_bench_command(CLI::App& app) {
  auto flags = std::make_shared<BenchFlags>();
  CLI::App* bench = app.add_subcommand("bench", "benchmarks (timings, never tests)");
  bench->require_subcommand(1);
  CLI::App* solver = bench->add_subcommand(
      "solver", "time of one IGM_E evaluation and one DEGM_E solve with each solver");
  flags->model.add_to(*solver);
  flags->options.add(*solver, {studies::StudyOption::within("--points", "random workspace points", &flags->points, 1),
                               studies::StudyOption::within("--seed", "seed of the random points", &flags->seed, 0),
                               studies::StudyOption::above("--min-seconds", "minimum time per measurement, s",
                                                           &flags->min_seconds, 0.0, kMaxMeasurementSeconds)});
  solver->add_flag("--json", flags->json, "machine-readable output");
  auto index = std::make_shared<IndexBenchFlags>();
  add_index_bench(*bench, index);
  CLI::App* index_cmd = bench->get_subcommand("index");
  const std::function<int(std::ostream&)> calibration = add_calibration_bench(*bench);
  const std::function<int(std::ostream&)> robots = add_robots_bench(*bench);
  const std::function<int(std::ostream&)> volume = add_volume_bench(*bench);
  const std::function<int(std::ostream&)> batch = add_batch_bench(*bench);
  return [flags, solver, index, index_cmd, calibration, robots, volume, batch](std::ostream& out) {
    if (const int code = batch(out); code >= 0) return code;
    if (const int code = calibration(out); code >= 0) return code;
    if (const int code = robots(out); code >= 0) return code;
    if (const int code = volume(out); code >= 0) return code;
    if (*index_cmd) {
      index->options.apply(*index_cmd);
      return run_index_bench(*index, out);
    }
    if (!*solver) return -1;
    flags->options.apply(*solver);
    return run_bench(*flags, out);
  };
}

}  // namespace cdpr::app
