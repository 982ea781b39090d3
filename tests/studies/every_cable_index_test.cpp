// The fast index where the equilibrium holds every cable (a rigid platform, a point mass
// under --cables all): against a Monte Carlo mean of the solvers themselves, its own
// refinement, and the thread count.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>

#include "core/robot/random_points.hpp"
#include "core/rigid/rigid_equilibrium.hpp"
#include "core/every_cable/every_cable_equilibrium.hpp"
#include "core/math/rotation.hpp"
#include "sensitivity/lattice_rule.hpp"
#include "studies/evaluation/rigid_record.hpp"
#include "studies/index/global_index.hpp"
#include "studies/index/graded_box.hpp"
#include "tests/studies/study_test_context.hpp"
#include "tests/temp_dir.hpp"

using namespace cdpr;
using core::Vec3;

namespace {

// Boxes that reach past the feasible region (over-tension or slack corners), so that the
// rule's feasibility at its points, each solved, is exercised.
const core::AxisBox kCdpr4Box{Vec3(-1.8, -1.5, 0.5), Vec3(1.5, 1.8, 4.6)};
const core::AxisBox kCogiroBox{Vec3(-6.8, -4.9, 0.5), Vec3(6.8, 4.9, 5.0)};

studies::IndexSettings fast(int cells, int samples = 256) { return {studies::IndexRule::kSurrogate, 0, cells, samples}; }

// Mean and standard error of a sample.
struct Moments {
  double sum = 0.0, sum2 = 0.0;
  void add(double x) { sum += x, sum2 += x * x; }
  double mean(double n) const { return sum / n; }
  double standard_error(double n) const { return std::sqrt((sum2 / n - mean(n) * mean(n)) / n); }
};

// The index's definition by uniform random points, each solved by the solver itself.
struct MonteCarlo {
  Moments error, orientation;
  double feasible = 0.0, points = 0.0;
};

MonteCarlo monte_carlo(const studies::StudyContext& ctx, const core::AxisBox& box, std::size_t n) {
  MonteCarlo mc;
  for (std::size_t i = 0; i < n; ++i) {
    Vec3 p;
    for (int k = 0; k < 3; ++k) p[k] = box.min[k] + (box.max[k] - box.min[k]) * core::keyed_uniform(7, i, k);
    mc.points += 1.0;
    if (ctx.robot.rigid_platform()) {
      const core::RigidResult r = core::solve_rigid_platform(ctx.robot, p, core::Mat3::Identity(), ctx.options);
      if (!r.feasible()) continue;
      mc.error.add(r.error), mc.orientation.add(r.orientation_error);
    } else {
      const core::EveryCableResult r = core::solve_every_cable(ctx.robot, p, ctx.options);
      if (!r.feasible()) continue;
      mc.error.add(r.error);
    }
    mc.feasible += 1.0;
  }
  return mc;
}

studies::StudyContext every_cable_context(const std::string& preset, core::Joint joint, const std::string& dir) {
  studies::StudyContext ctx = test::study_context(preset, joint, dir);
  if (!ctx.robot.rigid_platform()) ctx.options.model.cables = core::CableModel::kAll;
  return ctx;
}

// Returns the feasible fraction of the Monte Carlo points.
double check_against_monte_carlo(const studies::StudyContext& ctx, const core::AxisBox& box) {
  const studies::GlobalIndex g = studies::global_index(ctx, box, fast(6), "fast");
  const MonteCarlo mc = monte_carlo(ctx, box, 3000);
  const double fraction = mc.feasible / mc.points;
  INFO(ctx.configuration() << ": fast " << g.index << " +- " << g.error << ", Monte Carlo " << mc.error.mean(mc.feasible)
                           << " +- " << mc.error.standard_error(mc.feasible) << "; feasible " << g.feasible_fraction
                           << " vs " << fraction);
  CHECK(fraction > 0.3);
  CHECK(std::abs(g.index - mc.error.mean(mc.feasible)) < 4 * mc.error.standard_error(mc.feasible) + g.error);
  CHECK(std::abs(g.feasible_fraction - fraction) < 4 * std::sqrt(fraction * (1 - fraction) / mc.points) + 0.01);
  CHECK(g.solves == g.set_solves);  // one equilibrium per point, no set
  CHECK(g.solves <= 13 * 13 * 13 - 2);  // K = 6: 2196 points, the corner u = 0 not solved
  if (ctx.robot.rigid_platform()) {
    INFO("orientation: fast " << g.orientation_index << " +- " << g.orientation_index_error << ", Monte Carlo "
                              << mc.orientation.mean(mc.feasible) << " +- " << mc.orientation.standard_error(mc.feasible));
    CHECK(std::abs(g.orientation_index - mc.orientation.mean(mc.feasible)) <
          4 * mc.orientation.standard_error(mc.feasible) + g.orientation_index_error);
  } else {
    CHECK(std::isnan(g.orientation_index));
  }
  return fraction;
}

}  // namespace

TEST_CASE("Every-cable fast index: agrees with a Monte Carlo mean of the solvers", "[studies][index][every_cable]") {
  const test::TempDir dir;
  double smallest_fraction = 1.0;
  for (core::Joint joint : {core::Joint::kSR, core::Joint::kDR}) {
    smallest_fraction = std::min(smallest_fraction, check_against_monte_carlo(every_cable_context("cdpr4", joint, dir.path().string()), kCdpr4Box));
  }
  smallest_fraction = std::min(smallest_fraction, check_against_monte_carlo(every_cable_context("cogiro", core::Joint::kSR, dir.path().string()), kCogiroBox));
  CHECK(smallest_fraction < 0.99);  // the boxes reach past the feasible region
}

TEST_CASE("Every-cable fast index: a minimum tension moves the feasible region as the solver does",
          "[studies][index][every_cable]") {
  const test::TempDir dir;
  studies::StudyContext ctx = every_cable_context("cogiro", core::Joint::kSR, dir.path().string());
  ctx.options.model.min_tension = 100.0;  // N: in much of this box some cable falls below it
  check_against_monte_carlo(ctx, kCogiroBox);
  const studies::GlobalIndex with = studies::global_index(ctx, kCogiroBox, fast(4), "with");
  ctx.options.model.min_tension = 0.0;
  const studies::GlobalIndex without = studies::global_index(ctx, kCogiroBox, fast(4), "without");
  CHECK(with.feasible_fraction < without.feasible_fraction);
}

TEST_CASE("Every-cable fast index: its error estimate bounds the distance to a finer lattice",
          "[studies][index][every_cable]") {
  const test::TempDir dir;
  for (const auto& [preset, box] : {std::pair{"cdpr4", kCdpr4Box}, std::pair{"cogiro", kCogiroBox}}) {
    const studies::StudyContext ctx = every_cable_context(preset, core::Joint::kSR, dir.path().string());
    const studies::GlobalIndex coarse = studies::global_index(ctx, box, fast(4), "coarse");
    const studies::GlobalIndex fine = studies::global_index(ctx, box, fast(12), "fine");
    INFO(preset << ": K = 4: " << coarse.index << " +- " << coarse.error << "; K = 12: " << fine.index << " +- " << fine.error);
    CHECK(std::abs(coarse.index - fine.index) <= coarse.error);
    CHECK(fine.error < coarse.error);
    if (ctx.robot.rigid_platform()) {
      CHECK(std::abs(coarse.orientation_index - fine.orientation_index) <= coarse.orientation_index_error);
    }
  }
}

TEST_CASE("Every-cable fast index: the same bits for any thread count", "[studies][index][every_cable]") {
  const test::TempDir dir;
  studies::StudyContext ctx = every_cable_context("cogiro", core::Joint::kDR, dir.path().string());
  ctx.engine.threads = 1;
  const studies::GlobalIndex one = studies::global_index(ctx, kCogiroBox, fast(2), "one");
  ctx.engine.threads = 2;
  const studies::GlobalIndex two = studies::global_index(ctx, kCogiroBox, fast(2), "two");
  CHECK(one.index == two.index);
  CHECK(one.orientation_index == two.orientation_index);
  CHECK(one.error == two.error);
  CHECK(one.feasible_fraction == two.feasible_fraction);
}

TEST_CASE("Every-cable fast index: the lattice's points warm in the boustrophedon order: fewer iterations, the cold results",
          "[studies][index][every_cable][warm]") {
  core::Robot robot = core::preset_robot("cogiro");
  robot.pulley.joint = core::Joint::kDR;
  const Vec3 length = kCogiroBox.max - kCogiroBox.min;
  std::vector<double> weights;
  for (int k = 0; k < 3; ++k) weights.push_back(std::pow(length[k] / length.maxCoeff(), 2));
  const sensitivity::RankOneLattice lattice = sensitivity::embedded_lattice(4912, weights);
  const studies::GradedBox graded(kCogiroBox);
  std::vector<Vec3> points;
  for (const std::int64_t k : sensitivity::boustrophedon_order(lattice)) {
    const Eigen::VectorXd u = lattice.point(k);
    points.push_back(graded.position(Vec3(u[0], u[1], u[2])));
  }
  engine::EngineOptions warm, cold;
  cold.warm_starts = false;
  const core::EvaluationOptions options;
  const auto w = studies::evaluate_rigid(robot, points, {}, options, warm, studies::kLatticeNeighbour);
  const auto c = studies::evaluate_rigid(robot, points, {}, options, cold, studies::kLatticeNeighbour);
  long warm_iterations = 0, cold_iterations = 0;
  double gap = 0.0;
  std::size_t differ = 0;
  for (std::size_t i = 0; i < points.size(); ++i) {
    warm_iterations += w[i].cables.point.iterations, cold_iterations += c[i].cables.point.iterations;
    differ += w[i].cables.point.status != c[i].cables.point.status;
    if (c[i].cables.point.feasible()) gap = std::max(gap, (w[i].cables.point.p - c[i].cables.point.p).norm());
  }
  INFO("iterations: warm " << warm_iterations << ", cold " << cold_iterations);
  CHECK(differ == 0);
  CHECK(gap <= 1e-9);
  CHECK(warm_iterations < cold_iterations);
}

TEST_CASE("Every-cable fast index: its lattice solved warm, in the boustrophedon order, is the cold one",
          "[studies][index][every_cable][warm]") {
  const test::TempDir dir;
  for (core::Joint joint : {core::Joint::kSR, core::Joint::kDR}) {
    studies::StudyContext ctx = every_cable_context("cogiro", joint, dir.path().string());
    const studies::GlobalIndex warm = studies::global_index(ctx, kCogiroBox, fast(8), "warm");
    ctx.engine.warm_starts = false;
    const studies::GlobalIndex cold = studies::global_index(ctx, kCogiroBox, fast(8), "cold");
    INFO(core::to_string(joint) << ": warm " << warm.index << ", cold " << cold.index);
    CHECK(warm.counts.by_status == cold.counts.by_status);
    CHECK(warm.feasible == cold.feasible);
    CHECK(std::abs(warm.index - cold.index) <= 1e-9);
    CHECK(std::abs(warm.orientation_index - cold.orientation_index) <= 1e-9);
    CHECK(std::abs(warm.error - cold.error) <= 1e-9);
  }
}
