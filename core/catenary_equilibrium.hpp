#pragma once
// The point-mass platform's equilibrium with sagging cables (docs/sag.md): the force balance
// of core/catenary_balance.hpp solved by Levenberg-Marquardt (Ceres TinySolver) with its
// implicit Jacobian, for a three-cable set (the paper's model) or every cable.

#include <limits>
#include <vector>

#include "core/all_cable_equilibrium.hpp"
#include "core/all_cable_problem.hpp"
#include "core/catenary_balance.hpp"
#include "core/frame.hpp"
#include "core/point_evaluation.hpp"

namespace cdpr::core {

struct CatenarySolve {
  bool valid = false;  ///< every cable's catenary reached p (or the cable is slack there)
  Vec3 p = Vec3::Zero();
  double residual = std::numeric_limits<double>::infinity();  ///< ||r(p)||, N
  int iterations = 0;
  std::vector<CatenaryPull> pulls;  ///< each cable's at p
};

/// The balance solved from `start`.
CatenarySolve solve_catenary_balance(const CatenaryBalance& balance, const Vec3& start, int max_iterations);

/// One three-cable set of `problem` (its cables and unstretched lengths) with catenaries,
/// solved from the straight model's equilibrium of the set (or `start` where it has none),
/// classified as evaluate_problem does: kInaccessible where a catenary fails or p is not
/// below the set's pulleys, kNotConverged above kForceTolerance (SetResult::residual is the
/// force residual, N), then the tension limits on each cable's largest tension (at its sheave).
/// @throws std::invalid_argument for --tension-at desired (the catenary model checks the
///         tensions where the platform rests), or as make_catenary_balance.
SetResult evaluate_catenary_set(const Robot& robot, const DegmProblem& problem, const Vec3& p_des, const Vec3& start,
                                const EvaluationOptions& options);

/// The all-cable equilibrium (solve_all_cables' contract) with catenaries, solved from the
/// straight model's all-cable equilibrium for the same lengths, then from each three-cable
/// set's straight one, until one converges; tensions are each cable's largest (at its sheave),
/// 0 for a slack one. `problem` holds the unstretched lengths.
/// @throws std::invalid_argument as make_catenary_balance.
AllCableResult solve_all_cables_catenary(const Robot& robot, const Frame& frame, const AllCableProblem& problem,
                                         const Vec3& p_des, const EvaluationOptions& options,
                                         const CommandedLengths* commanded);

/// Refuses options the catenary model does not have: rigid cables (an inextensible catenary
/// has no finite E S here) and --tension-at desired.
void require_catenary_options(const ModelOptions& model);

}  // namespace cdpr::core
