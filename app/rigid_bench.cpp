#include "app/rigid_bench.hpp"

#include <fmt/format.h>
#include <fmt/ostream.h>

#include <algorithm>
#include <limits>
#include <nlohmann/json.hpp>

#include "app/bench_clock.hpp"
#include "app/model_flags.hpp"
#include "app/warm_start_bench.hpp"
#include "core/robot/random_points.hpp"
#include "core/rigid/rigid_equilibrium.hpp"

namespace cdpr::app {

namespace {

struct MethodRun {
  core::RigidJacobian method;
  double ns_per_pose = 0.0;
  int feasible = 0;
  double mean_iterations = 0.0;
  double max_gap = 0.0;  ///< largest distance from the analytic method's pose, m
  double ns_per_step = 0.0;  ///< one wrench with its Jacobian at the analytic method's equilibria
};

// Where the steps are timed: each feasible equilibrium of the analytic method.
struct StepPoint {
  core::RigidProblem problem;
  core::Vec3 p;
  core::Mat3 R;
};

// Solves every pose once with `method`: feasibility, iterations, agreement with the analytic
// method's poses; keeps the poses the analytic method solved, the ones timed.
MethodRun check(const core::Robot& robot, const core::EvaluationOptions& options, const core::Mat3& R_des,
                const std::vector<core::Vec3>& poses, const std::vector<core::RigidResult>& reference,
                core::RigidJacobian method, std::vector<core::Vec3>* timed) {
  MethodRun run{method};
  timed->clear();
  for (std::size_t i = 0; i < poses.size(); ++i) {
    const core::RigidResult r = core::solve_rigid_platform(robot, poses[i], R_des, options, method);
    run.feasible += r.feasible();
    run.mean_iterations += r.iterations;
    if (r.feasible() && reference[i].feasible()) run.max_gap = std::max(run.max_gap, (r.p - reference[i].p).norm());
    if (reference[i].feasible()) timed->push_back(poses[i]);
  }
  run.mean_iterations /= static_cast<double>(std::max<std::size_t>(1, poses.size()));
  return run;
}

// Nanoseconds per pose, the poses repeated until `min_seconds` have passed.
double time_per_pose(const core::Robot& robot, const core::EvaluationOptions& options, const core::Mat3& R_des,
                     const std::vector<core::Vec3>& timed, core::RigidJacobian method, double min_seconds) {
  if (timed.empty()) return 0.0;
  double sink = 0.0;
  const double ns = ns_per_item(min_seconds, [&] {
    for (const core::Vec3& p : timed) sink += core::solve_rigid_platform(robot, p, R_des, options, method).p.z();
    return timed.size();
  });
  return ns + 0.0 * sink;
}

// Nanoseconds per solver step (the wrench with its Jacobian by `method`, what one Newton
// iteration pays besides its line search) at the equilibria, repeated until `min_seconds`.
double time_per_step(const std::vector<StepPoint>& points, core::RigidJacobian method, double min_seconds) {
  if (points.empty()) return 0.0;
  double sink = 0.0;
  core::EnergyIterate at;
  const double ns = ns_per_item(min_seconds, [&] {
    for (const StepPoint& s : points) {
      core::evaluate_energy_iterate(s.problem, s.p, s.R, &at);
      sink += core::rigid_wrench_jacobian(s.problem, method, at)(0, 0);
    }
    return points.size();
  });
  return ns + 0.0 * sink;
}

std::vector<StepPoint> step_points(const core::Robot& robot, const core::EvaluationOptions& options,
                                   const core::Mat3& R_des, const std::vector<core::Vec3>& poses,
                                   const std::vector<core::RigidResult>& reference) {
  std::vector<StepPoint> points;
  for (std::size_t i = 0; i < poses.size(); ++i) {
    if (!reference[i].feasible()) continue;
    points.push_back({core::make_rigid_problem(robot, poses[i], R_des, options.model.exact_dr), reference[i].p,
                      reference[i].R});
  }
  return points;
}

// Every method in alternating rounds, so that the machine's drift (a shared virtual CPU)
// reaches them alike; the fastest round of each, as timeit does.
std::vector<MethodRun> measure_methods(const core::Robot& robot, const core::EvaluationOptions& options,
                                       const core::Mat3& R_des, const std::vector<core::Vec3>& poses,
                                       double min_seconds) {
  std::vector<core::RigidResult> reference;
  for (const core::Vec3& p : poses) reference.push_back(core::solve_rigid_platform(robot, p, R_des, options));
  std::vector<MethodRun> runs;
  std::vector<core::Vec3> timed;
  for (core::RigidJacobian method : core::kRigidJacobianNames.values()) {
    runs.push_back(check(robot, options, R_des, poses, reference, method, &timed));
    runs.back().ns_per_pose = std::numeric_limits<double>::infinity();
  }
  const std::vector<StepPoint> points = step_points(robot, options, R_des, poses, reference);
  for (MethodRun& run : runs) run.ns_per_step = std::numeric_limits<double>::infinity();
  constexpr int kRounds = 5;
  for (int round = 0; round < kRounds; ++round) {
    for (MethodRun& run : runs) {
      run.ns_per_pose = std::min(run.ns_per_pose, time_per_pose(robot, options, R_des, timed, run.method, min_seconds / kRounds));
      run.ns_per_step = std::min(run.ns_per_step, time_per_step(points, run.method, 0.2 * min_seconds / kRounds));
    }
  }
  return runs;
}

nlohmann::json run_json(const MethodRun& r, const MethodRun& analytic) {
  return {{"method", core::to_string(r.method)},
          {"ns_per_pose", r.ns_per_pose},
          {"feasible", r.feasible},
          {"mean_iterations", r.mean_iterations},
          {"max_pose_gap_m", r.max_gap},
          {"over_analytic", r.ns_per_pose / analytic.ns_per_pose},
          {"ns_per_step", r.ns_per_step},
          {"step_over_analytic", r.ns_per_step / analytic.ns_per_step}};
}

}  // namespace

int run_rigid_bench(const core::Robot& robot, const core::EvaluationOptions& options, const RigidBenchSettings& settings,
                    std::ostream& out) {
  const core::Mat3 R_des = core::rotation_from_rpy(options.model.orientation);
  const std::vector<core::Vec3> poses = core::random_frame_points(robot, settings.points, settings.seed);
  const std::vector<MethodRun> runs = measure_methods(robot, options, R_des, poses, settings.min_seconds);
  constexpr double kWarmSpacing = 0.2;  // m: the cells of study cogiro's volumes
  const WarmStartBench warm = run_warm_start_bench(robot, options, kWarmSpacing);
  if (settings.json) {
    nlohmann::json doc = {{"robot", robot.name}, {"points", settings.points}, {"seed", settings.seed}, {"threads", 1},
                          {"warm_starts", warm_start_bench_json(warm)}};
    for (const MethodRun& r : runs) doc["rigid_platform"].push_back(run_json(r, runs.front()));
    out << doc.dump(2) << '\n';
    return 0;
  }
  fmt::print(out, "{}\n{} random poses (seed {}), 1 thread; times over the poses the analytic method solves "
             "(five alternating rounds, the fastest of each)\n",
             describe(robot, options), settings.points, settings.seed);
  for (const MethodRun& r : runs) {
    fmt::print(out, "rigid platform, {:<20} {:8.1f} us/pose  = {:5.2f} x analytic  feasible {}/{}  "
               "({:.1f} iterations, largest pose gap {:.1e} m)\n",
               core::to_string(r.method) + " J", r.ns_per_pose * 1e-3, r.ns_per_pose / runs.front().ns_per_pose, r.feasible,
               settings.points, r.mean_iterations, r.max_gap);
  }
  fmt::print(out, "one step (the wrench and its Jacobian) at the analytic method's equilibria:");
  for (const MethodRun& r : runs) {
    fmt::print(out, "  {} {:.2f} us ({:.2f} x)", core::to_string(r.method), r.ns_per_step * 1e-3,
               r.ns_per_step / runs.front().ns_per_step);
  }
  fmt::print(out, "\n");
  print_warm_start_bench(out, warm, kWarmSpacing);
  return 0;
}

}  // namespace cdpr::app
