#include "app/catenary_bench.hpp"

#include <fmt/format.h>
#include <fmt/ostream.h>

#include <algorithm>
#include <functional>
#include <limits>
#include <nlohmann/json.hpp>

#include "app/bench_clock.hpp"
#include "app/model_flags.hpp"
#include "core/every_cable/every_cable_equilibrium.hpp"
#include "core/robot/random_points.hpp"
#include "core/rigid/rigid_equilibrium.hpp"

namespace cdpr::app {

namespace {

// One desired pose solved: feasible, and the pose reached.
struct Solved {
  bool feasible = false;
  core::Vec3 p = core::Vec3::Zero();
};

using Solver = std::function<Solved(const core::Vec3&)>;

Solver solver_for(const core::Robot& robot, const core::EvaluationOptions& options) {
  if (robot.rigid_platform()) {
    return [&robot, options](const core::Vec3& p) {
      const core::RigidResult r = core::solve_rigid_platform(robot, p, core::desired_rotation(robot, options.model), options);
      return Solved{r.feasible(), r.p};
    };
  }
  if (options.model.cables == core::CableModel::kAll) {
    return [&robot, options](const core::Vec3& p) {
      const core::EveryCableResult r = core::solve_every_cable(robot, p, options);
      return Solved{r.feasible(), r.p};
    };
  }
  return [&robot, options](const core::Vec3& p) {
    const core::PointResult r = core::evaluate_point(robot, p, options);
    return Solved{r.feasible(), r.feasible() ? r.chosen().p : core::Vec3::Zero()};
  };
}

// Nanoseconds per pose, the points repeated until `min_seconds` have passed.
double time_per_pose(const std::vector<core::Vec3>& points, double min_seconds, const Solver& solve, double* sink) {
  return ns_per_item(min_seconds, [&] {
    for (const core::Vec3& p : points) *sink += solve(p).p.z();
    return points.size();
  });
}

struct CatenaryBench {
  int points = 0, straight_feasible = 0, catenary_feasible = 0;
  double straight_ns = 0.0, catenary_ns = 0.0;
  double largest_move = 0.0, median_move = 0.0;  ///< |p_catenary - p_straight| where both are feasible, m
};

CatenaryBench measure(const core::Robot& robot, const core::EvaluationOptions& options, const RigidBenchSettings& settings) {
  core::EvaluationOptions straight = options;
  straight.model.cable_shape = core::CableShape::kStraight;
  const Solver with_sag = solver_for(robot, options), without = solver_for(robot, straight);
  const std::vector<core::Vec3> points = core::random_frame_points(robot, settings.points, settings.seed);
  CatenaryBench b;
  b.points = static_cast<int>(points.size());
  std::vector<double> moves;
  for (const core::Vec3& p : points) {
    const Solved s = without(p), c = with_sag(p);
    b.straight_feasible += s.feasible;
    b.catenary_feasible += c.feasible;
    if (s.feasible && c.feasible) moves.push_back((c.p - s.p).norm());
  }
  if (!moves.empty()) {
    std::sort(moves.begin(), moves.end());
    b.largest_move = moves.back();
    b.median_move = moves[moves.size() / 2];
  }
  // Alternating rounds, so that the machine's drift (a shared virtual CPU) reaches both models
  // alike; the fastest round of each, as timeit does.
  constexpr int kRounds = 5;
  double sink = 0.0;
  b.straight_ns = b.catenary_ns = std::numeric_limits<double>::infinity();
  for (int round = 0; round < kRounds; ++round) {
    b.straight_ns = std::min(b.straight_ns, time_per_pose(points, settings.min_seconds / kRounds, without, &sink));
    b.catenary_ns = std::min(b.catenary_ns, time_per_pose(points, settings.min_seconds / kRounds, with_sag, &sink));
  }
  if (sink == 42.0) b.points += 0;  // keeps the timed work observable
  return b;
}

std::string model_name(const core::Robot& robot, const core::EvaluationOptions& options) {
  if (robot.rigid_platform()) return "rigid platform";
  return options.model.cables == core::CableModel::kAll ? "every cable" : "best3 (every candidate set)";
}

}  // namespace

int run_catenary_bench(const core::Robot& robot, const core::EvaluationOptions& options, const RigidBenchSettings& settings,
                       std::ostream& out) {
  const CatenaryBench b = measure(robot, options, settings);
  const double ratio = b.catenary_ns / b.straight_ns;
  if (settings.json) {
    const nlohmann::json doc = {{"model", model_name(robot, options)}, {"linear_mass", robot.cable.linear_mass},
                                {"points", b.points},                  {"seed", settings.seed},
                                {"straight_ns", b.straight_ns},        {"catenary_ns", b.catenary_ns},
                                {"catenary_over_straight", ratio},     {"straight_feasible", b.straight_feasible},
                                {"catenary_feasible", b.catenary_feasible}, {"largest_move_m", b.largest_move},
                                {"median_move_m", b.median_move}};
    out << doc.dump(2) << '\n';
    return 0;
  }
  fmt::print(out, "{}\n", describe(robot, options));
  fmt::print(out, "{} random points (seed {}), {}, 1 thread\n", b.points, settings.seed, model_name(robot, options));
  fmt::print(out, "per desired pose: straight {:.1f} us (feasible {}), catenary {:.1f} us (feasible {}) = {:.2f} x straight\n",
             b.straight_ns * 1e-3, b.straight_feasible, b.catenary_ns * 1e-3, b.catenary_feasible, ratio);
  fmt::print(out, "the weight moves the platform by {:.3f} mm (median), {:.3f} mm (largest) where both are feasible\n",
             b.median_move * 1e3, b.largest_move * 1e3);
  if (robot.cable.linear_mass == 0.0) fmt::print(out, "note: cable.linear_mass is 0 (weightless catenaries); set --linear-mass\n");
  return 0;
}

}  // namespace cdpr::app
