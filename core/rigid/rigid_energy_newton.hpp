#pragma once
// Newton's method on a rigid platform's potential energy V (MODEL.md §9): the step solves
// the stiffness (V's Hessian, minus the symmetric part of the wrench's Jacobian) against
// the wrench, and a line search on V decides how far to go.
//
// Why not Levenberg-Marquardt on the residual alone: |r|^2 is a poor guide where a cable
// switches between slack and taut. A Newton step from a pose with a cable slack overshoots
// into the stiffness of that cable once taut, |r| jumps, and LM's trust region creeps along
// the switch at a few per cent per step (tens of iterations at a tenth of CoGiRo's poses).
// V is continuous with its gradient there and falls along every Newton step while the
// stiffness is positive definite, so the line search on V takes the step up to the switch in
// one go. A step that halves |r| is taken too if V rises by no more than the step's
// first-order change and its round-off: near the root V's changes are below its round-off.
//
// For the bisector DR the residual is not quite V's gradient (their roots differ by about
// 1e-7 m): the step solves the symmetric part of the residual's Jacobian, the last steps are
// taken for halving |r|, and the root found is the residual's (the convergence is linear
// there, at the rate of the Jacobian's small antisymmetric part).

#include <functional>
#include <vector>

#include "core/cable/cable_geometry.hpp"
#include "core/rigid/rigid_problem.hpp"

namespace cdpr::core {

/// One evaluation at (p, R): the residual [F; R^T M], V, and each cable's geometry (for the
/// analytic Jacobian; empty for the exact DR, whose derivatives are Jets).
struct EnergyIterate {
  Vec3 p = Vec3::Zero();
  Mat3 R = Mat3::Identity();
  bool valid = false;  ///< false where a cable's geometry breaks
  Vec6 residual = Vec6::Zero();
  double energy = 0.0;  ///< J
  /// V's round-off, J: 16 machine epsilons of the sizes its terms are computed from (each
  /// taut cable's tension times its length, the weight times the height of G).
  double energy_round_off = 0.0;
  std::vector<CableGeometry<double>> cables;
};

/// Evaluates the residual, V and (but for the exact DR) the cables at (p, R), in one pass
/// over the cables.
void evaluate_energy_iterate(const RigidProblem& problem, const Vec3& p, const Mat3& R, EnergyIterate* at);

/// d[F; R^T M]/d(p, w) at an iterate (w = 0: R exp([w]x)).
using WrenchJacobian = std::function<Mat6(const EnergyIterate&)>;

struct EnergyNewtonResult {
  EnergyIterate at;  ///< the last iterate accepted
  int iterations = 0;
};

/// Newton on V from (start, R_start) until |r|^2 / 2 < stop_cost, no step goes down V, or
/// `max_iterations`; `jacobian` is asked once per iteration, at the iterate it starts from.
/// Where the stiffness is not positive definite (far from the equilibrium, or on a soft
/// mode), it is shifted by a multiple of the identity until it is: the step is then between
/// Newton's and steepest descent's.
EnergyNewtonResult newton_on_energy(const RigidProblem& problem, const Vec3& start, const Mat3& R_start,
                                    int max_iterations, double stop_cost, const WrenchJacobian& jacobian);

}  // namespace cdpr::core
