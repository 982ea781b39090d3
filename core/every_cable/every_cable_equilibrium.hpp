#pragma once
// The all-cable elastic equilibrium (MODEL.md §8): the winches pay out the standard lengths
// L0_i = L_TS,i(p_des) of every cable, each cable is linear-elastic and cannot push,
//   t_i(p) = E_i S max(0, L_TE,i(p) - L0_i) / L0_i,
// and the platform rests where sum_i t_i(p) u_Ei(p) = (0, 0, -M g). For m = 3 with every
// tension positive this is DEGM_E; for a redundant robot no set is chosen: the slack
// cables are those whose path is no longer than their unstretched length.

#include <string>
#include <vector>

#include "core/model/commanded_lengths.hpp"
#include "core/model/force_tolerance.hpp"
#include "core/three_cable/point_evaluation.hpp"

namespace cdpr::core {

struct EveryCableResult {
  SetStatus status = SetStatus::kNotConverged;  ///< kConverged is feasible
  Vec3 p_des = Vec3::Zero();
  Vec3 p = Vec3::Zero();          ///< the equilibrium, m
  double error = 0.0;             ///< ||p - p_des||, m
  std::vector<double> tensions;   ///< N, in cable order, 0 for a slack cable
  std::vector<int> slack;         ///< 0-based numbers of the slack cables
  double force_residual = 0.0;    ///< ||sum t_i u_Ei - w_ext||, N
  int iterations = 0;
  bool feasible() const { return status == SetStatus::kConverged; }
};

/// How the equilibrium is found. kForceBalance, the default, was chosen on measurements
/// (`cdpr bench solver`, docs/redundancy.md): Levenberg-Marquardt on the force balance with
/// the analytic Jacobian (Jets under exact DR). kForceBalanceJets is the same with Jets
/// everywhere; kEnergy minimises the potential energy with Ceres' line-search solver
/// (BFGS), for SR pulleys and exact DR only.
enum class EveryCableMethod { kForceBalance, kForceBalanceJets, kEnergy };

inline constexpr auto kEveryCableMethodNames =
    enum_names(std::pair{EveryCableMethod::kForceBalance, "force-balance"},
               std::pair{EveryCableMethod::kForceBalanceJets, "force-balance-jets"}, std::pair{EveryCableMethod::kEnergy, "energy"});
static_assert(kEveryCableMethodNames.complete(), "name every EveryCableMethod in kEveryCableMethodNames");

inline std::string to_string(EveryCableMethod method) { return kEveryCableMethodNames.name(method); }

/// Whether the potential energy's minimum is the equilibrium (kEnergy applies): elastic
/// cables, and SR pulleys or the exact DR (with the bisector DR it is not stationary there).
bool energy_is_equilibrium(const Robot& robot, const ModelOptions& model);

/// The equilibrium of every cable for the lengths commanded at p_des, solved by `method`
/// (the force balance by Levenberg-Marquardt, Ceres TinySolver) from each
/// three-cable set's DEGM_E equilibrium in turn, then from p_des (or the first pose below
/// it with three taut cables) and lower, until one converges. Status:
/// kInaccessible when a cable's geometry breaks, the pose is not below every pulley or not
/// inside the frame (through the floor),
/// kOverTension when a tension exceeds T_a, kNotConverged when the residual stays above
/// kForceTolerance. Strict mode and the tension check at p_des do not apply (a slack cable
/// is part of the equilibrium).
/// With `commanded`, the winches pay out those lengths instead (compensation), and the solves
/// from p_des start from p_des + commanded->start_offset.
/// @throws std::invalid_argument for rigid cables (the lengths over-determine the pose),
///         p_des outside the frame, kEnergy with the bisector DR, or commanded lengths that
///         are not one finite positive length per cable.
EveryCableResult solve_every_cable(const Robot& robot, const Vec3& p_des, const EvaluationOptions& options,
                                EveryCableMethod method = EveryCableMethod::kForceBalance,
                                const CommandedLengths* commanded = nullptr);

}  // namespace cdpr::core
