#include "app/bench_command.hpp"

#include <fmt/format.h>
#include <fmt/ostream.h>

#include <chrono>
#include <memory>
#include <nlohmann/json.hpp>

#include "core/random_points.hpp"
#include "app/model_flags.hpp"
#include "app/study_options.hpp"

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
  using Clock = std::chrono::steady_clock;
  long long runs = 0;
  const auto start = Clock::now();
  double elapsed = 0.0;
  do {
    for (const Case& c : cases) body(c);
    runs += static_cast<long long>(cases.size());
    elapsed = std::chrono::duration<double>(Clock::now() - start).count();
  } while (elapsed < min_seconds);
  return elapsed * 1e9 / static_cast<double>(runs);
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
      t.sink += core::cable_geometry<double>(c.problem.A[k], c.problem.C[k], c.problem.pulley, c.p_des,
                                             c.problem.exact_dr)
                    .L_TE;
    }
  });
  t.newton_ns = time_per_case(cases, min_seconds, [&](const Case& c) { t.sink += core::solve_degm(c.problem, c.p_des, newton).p.z(); });
  t.paper_ns = time_per_case(cases, min_seconds, [&](const Case& c) { t.sink += core::solve_degm(c.problem, c.p_des, paper).p.z(); });
  return t;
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

void print_json(std::ostream& out, const BenchFlags& flags, const core::Robot& robot, std::size_t cases,
                const Timings& t, const Agreement& a) {
  const nlohmann::json doc = {{"igm_e_ns", t.igm_ns},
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
                              {"checksum", t.sink}};
  out << doc.dump(2) << '\n';
}

void print_text(std::ostream& out, const BenchFlags& flags, std::size_t cases, const Timings& t, const Agreement& a,
                double epsilon_p) {
  fmt::print(out, "{} random points (seed {}), {} feasible (point, set) pairs, 1 thread\n", flags.points, flags.seed, cases);
  fmt::print(out, "IGM_E, 3 cables     {:10.1f} ns\n", t.igm_ns);
  fmt::print(out, "solve, newton       {:10.1f} ns  = {:.2f} IGM_E  ({:.2f} iterations)\n", t.newton_ns,
             t.newton_ns / t.igm_ns, a.newton_iterations);
  fmt::print(out, "solve, paper        {:10.1f} ns  = {:.2f} x newton  ({:.1f} geometric steps)\n", t.paper_ns,
             t.paper_ns / t.newton_ns, a.paper_steps);
  fmt::print(out, "largest |p_newton - p_paper| = {:.2e} m (paper eps_P = {:g} m); the paper's "
             "scheme failed on {} of {} pairs\n",
             a.max_gap, epsilon_p, a.paper_failures, cases);
}

int run_bench(const BenchFlags& flags, std::ostream& out) {
  const core::Robot robot = flags.model.robot_model();
  const core::EvaluationOptions options = flags.model.evaluation_options();
  const std::vector<Case> cases = feasible_cases(robot, options, flags);
  core::SolverOptions newton = options.solver, paper = options.solver;
  newton.kind = core::SolverKind::kNewton;
  paper.kind = core::SolverKind::kPaper;
  const Timings timings = time_solvers(cases, newton, paper, flags.min_seconds);
  const Agreement agreement = compare_solvers(cases, newton, paper);
  if (flags.json) {
    print_json(out, flags, robot, cases.size(), timings, agreement);
  } else {
    fmt::print(out, "{}\n", describe(robot, options));
    print_text(out, flags, cases.size(), timings, agreement, paper.epsilon_p);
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
  return [flags, solver](std::ostream& out) {
    if (!*solver) return -1;
    flags->options.apply(*solver);
    return run_bench(*flags, out);
  };
}

}  // namespace cdpr::app
