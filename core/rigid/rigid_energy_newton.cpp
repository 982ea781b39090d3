#include "core/rigid/rigid_energy_newton.hpp"

#include <Eigen/Cholesky>
#include <algorithm>
#include <cmath>
#include <limits>
#include <utility>

namespace cdpr::core {

namespace {

// Armijo's sufficient decrease of V, as a fraction of its first-order prediction.
constexpr double kArmijo = 1e-4;
// The line search's halvings before it gives up (a step of 2^-40 of Newton's).
constexpr int kHalvings = 40;

bool descends(const Eigen::LDLT<Mat6>& ldlt, const Vec6& step, const Vec6& residual) {
  return ldlt.info() == Eigen::Success && ldlt.isPositive() && residual.dot(step) > 0.0;
}

// H d = r with H = -(J + J^T) / 2 (V's Hessian where V has one: at w = 0 the Jacobian's
// antisymmetric part is [R^T M]x / 2, which V's Hessian has not) and r = -grad V. H is
// shifted by mu I where it is not positive definite, mu from 1e-6 of its largest diagonal
// term (or of the stiffest cable's k: with every cable slack and c = 0, H is 0) and ten times
// larger each time. A point-mass platform's rotation block is zero: LDLT leaves its zero
// pivots' components of the step at 0. False when no shift gives a step down V.
bool newton_step(const Mat6& J, const Vec6& residual, const std::vector<StretchLaw>& laws, Vec6* step) {
  const Mat6 H = -0.5 * (J + J.transpose());
  Eigen::LDLT<Mat6> ldlt(H);
  *step = ldlt.solve(residual);
  const double scale = std::max(H.diagonal().cwiseAbs().maxCoeff(), stiffest_cable(laws));
  for (double mu = 1e-6 * scale; !descends(ldlt, *step, residual) && mu < 1e3 * scale; mu *= 10.0) {
    ldlt.compute(H + mu * Mat6::Identity());
    *step = ldlt.solve(residual);
  }
  return descends(ldlt, *step, residual);
}

// Whether V has gone down enough at `fraction` of the step: by Armijo's rule, or, where |r|
// halves, by at least minus the first-order size of the step's change of V and V's
// round-off (near the root V's changes are below its round-off). The bisector DR's residual
// has its root off V's minimum (V rises on the way there): halving |r| is enough for it.
bool accept(const EnergyIterate& here, const EnergyIterate& trial, const Vec6& step, double fraction,
            bool exact_energy) {
  const double slope = -here.residual.dot(step);  // dV along the step
  if (trial.energy <= here.energy + kArmijo * fraction * slope) return true;
  if (!(trial.residual.norm() <= 0.5 * here.residual.norm())) return false;
  const double first_order = fraction * here.residual.norm() * step.norm();
  return !exact_energy || trial.energy <= here.energy + first_order + here.energy_round_off + trial.energy_round_off;
}

// The first of the fractions 1, 1/2, 1/4, ... of the step that `accept` takes.
bool line_search(const RigidProblem& problem, const EnergyIterate& here, const Vec6& step, EnergyIterate* trial) {
  const bool exact_energy = residual_is_energy_gradient(problem);
  double fraction = 1.0;
  for (int k = 0; k < kHalvings; ++k, fraction *= 0.5) {
    const Vec3 w = fraction * step.tail<3>();
    evaluate_energy_iterate(problem, here.p + fraction * step.head<3>(), here.R * rotation_exp(w), trial);
    if (trial->valid && accept(here, *trial, step, fraction, exact_energy)) return true;
  }
  return false;
}

}  // namespace

void evaluate_energy_iterate(const RigidProblem& problem, const Vec3& p, const Mat3& R, EnergyIterate* at) {
  at->p = p;
  at->R = R;
  at->cables.clear();
  if (problem.exact_dr) {
    at->valid = platform_wrench<double>(problem, p, R, Vec3::Zero(), &at->residual) &&
                platform_energy<double>(problem, p, R, Vec3::Zero(), &at->energy);
    // The terms' sizes are not kept here: 1e3 eps of V, a looser bound than 16 eps of them.
    at->energy_round_off = 1e3 * std::numeric_limits<double>::epsilon() * (std::abs(at->energy) + 1.0);
    return;
  }
  at->valid = platform_wrench_keeping_cables(problem, p, R, &at->residual, &at->cables);
  if (!at->valid) return;
  const Robot& robot = *problem.robot;
  double energy = robot.platform_mass * robot.gravity * (p + R * robot.center_of_mass).z();
  double sizes = std::abs(energy);
  for (std::size_t k = 0; k < at->cables.size(); ++k) {
    const double stretch = at->cables[k].L_TE - problem.L0[k];
    if (!(stretch > 0.0)) continue;
    energy += problem.laws[k].energy(stretch);
    sizes += problem.laws[k].tension(stretch) * at->cables[k].L_TE;
  }
  at->energy = energy;
  at->energy_round_off = 16.0 * std::numeric_limits<double>::epsilon() * sizes;
}

EnergyNewtonResult newton_on_energy(const RigidProblem& problem, const Vec3& start, const Mat3& R_start,
                                    int max_iterations, double stop_cost, const WrenchJacobian& jacobian) {
  EnergyNewtonResult out;
  evaluate_energy_iterate(problem, start, R_start, &out.at);
  EnergyIterate trial;
  while (out.iterations < max_iterations && out.at.valid && !(0.5 * out.at.residual.squaredNorm() < stop_cost)) {
    Vec6 step;
    if (!newton_step(jacobian(out.at), out.at.residual, problem.laws, &step)) break;
    if (!line_search(problem, out.at, step, &trial)) break;
    std::swap(out.at, trial);
    ++out.iterations;
  }
  return out;
}

}  // namespace cdpr::core
