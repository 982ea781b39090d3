#include "core/rigid_energy_newton.hpp"

#include <Eigen/Cholesky>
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

// H d = r with H = -(J + J^T) / 2 (V's Hessian where V has one) and r = -grad V; H shifted by
// mu I where it is not positive definite, mu from 1e-6 of its largest diagonal term and ten
// times larger each time. A point-mass platform's rotation block is zero: LDLT leaves its
// zero pivots' components of the step at 0. False when no shift gives a step down V.
bool newton_step(const Mat6& J, const Vec6& residual, Vec6* step) {
  const Mat6 H = -0.5 * (J + J.transpose());
  Eigen::LDLT<Mat6> ldlt(H);
  *step = ldlt.solve(residual);
  const double scale = H.diagonal().cwiseAbs().maxCoeff();
  for (double mu = 1e-6 * scale; !descends(ldlt, *step, residual) && mu < 1e3 * scale; mu *= 10.0) {
    ldlt.compute(H + mu * Mat6::Identity());
    *step = ldlt.solve(residual);
  }
  return descends(ldlt, *step, residual);
}

// The first of the fractions 1, 1/2, 1/4, ... of the step where V falls by Armijo's rule, or
// where |r| halves (near the root V's changes are below its round-off).
bool line_search(const RigidProblem& problem, const EnergyIterate& here, const Vec6& step, EnergyIterate* trial) {
  const double slope = -here.residual.dot(step);  // dV along the step
  const double half_residual = 0.5 * here.residual.norm();
  double fraction = 1.0;
  for (int k = 0; k < kHalvings; ++k, fraction *= 0.5) {
    const Vec3 w = fraction * step.tail<3>();
    evaluate_energy_iterate(problem, here.p + fraction * step.head<3>(), here.R * rotation_exp(w), trial);
    if (!trial->valid) continue;
    if (trial->energy <= here.energy + kArmijo * fraction * slope || trial->residual.norm() <= half_residual) {
      return true;
    }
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
    return;
  }
  at->valid = platform_wrench_keeping_cables(problem, p, R, &at->residual, &at->cables);
  if (!at->valid) return;
  const Robot& robot = *problem.robot;
  double energy = robot.platform_mass * robot.gravity * (p + R * robot.center_of_mass).z();
  for (std::size_t k = 0; k < at->cables.size(); ++k) {
    const double stretch = at->cables[k].L_TE - problem.L0[k];
    if (stretch > 0.0) energy += 0.5 * problem.stiffness[k] * stretch * stretch;
  }
  at->energy = energy;
}

EnergyNewtonResult newton_on_energy(const RigidProblem& problem, const Vec3& start, const Mat3& R_start,
                                    int max_iterations, double stop_cost, const WrenchJacobian& jacobian) {
  EnergyNewtonResult out;
  evaluate_energy_iterate(problem, start, R_start, &out.at);
  EnergyIterate trial;
  while (out.iterations < max_iterations && out.at.valid && !(0.5 * out.at.residual.squaredNorm() < stop_cost)) {
    Vec6 step;
    if (!newton_step(jacobian(out.at), out.at.residual, &step) || !line_search(problem, out.at, step, &trial)) break;
    std::swap(out.at, trial);
    ++out.iterations;
  }
  return out;
}

}  // namespace cdpr::core
