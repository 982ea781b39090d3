#pragma once
// One commanded pose's equilibrium as equations F(x; robot) = 0 in the pose unknowns x, and
// how the pose moves with the robot's parameters: what calibration fits (docs/calibration.md).
// The pose derivatives come from the implicit function theorem, dx/dθ = -F_x⁻¹ ∂F/∂θ, with
// F_x by Jets (straight cables) or the catenaries' implicit Jacobians (options.model.cable_shape,
// docs/sag.md), and ∂F/∂θ by central differences of F at the fixed pose: no solve per parameter.

#include <Eigen/Core>
#include <functional>
#include <vector>

#include "core/three_cable/point_evaluation.hpp"

namespace cdpr::core {

/// Which equations hold the platform. With catenary cables each is the catenaries' balance of
/// the same cables (core/sag/catenary_balance.hpp), in N (and N m).
enum class EquilibriumKind {
  kThreeCables,    ///< DEGM_E of one three-cable set (MODEL.md §5), residual in m (catenaries: N)
  kEveryCable,     ///< the every-cable force balance of a point mass (§8), N
  kRigidPlatform,  ///< the wrench on a rigid platform [F; R^T M] (§9), N and N m
};

/// The equations of one commanded pose.
struct EquilibriumEquations {
  EquilibriumKind kind = EquilibriumKind::kThreeCables;
  CableSet set{};                 ///< kThreeCables: the active cables
  std::vector<double> commanded;  ///< every cable's commanded length, m (unstretched: + offset)
  Vec3 p_des = Vec3::Zero();      ///< the desired pose the command was computed for
  Mat3 R_des = Mat3::Identity();
  /// 3 (the position) or 6 (and the local rotation w, R exp([w]x)).
  int unknowns() const { return kind == EquilibriumKind::kRigidPlatform ? 6 : 3; }
};

/// A platform pose: p, and R (the identity for a point mass).
struct PlatformPose {
  Vec3 p = Vec3::Zero();
  Mat3 R = Mat3::Identity();
};

/// F at `pose` and, when `F_x` is not null, its Jacobian with respect to (p[, w]) at w = 0.
/// False where a cable's geometry breaks.
bool equilibrium_residual(const Robot& robot, const ModelOptions& model, const EquilibriumEquations& equations,
                          const PlatformPose& pose, Eigen::VectorXd* F, Eigen::MatrixXd* F_x);

/// The largest |F_k| of a solved pose: the solvers' tolerances (the Newton solver's residual
/// tolerance in m, kForceTolerance, the rigid problem's wrench tolerance).
double equilibrium_tolerance(const Robot& robot, const EvaluationOptions& options, const EquilibriumEquations& equations);

/// Newton's method from `pose`, a nearby equilibrium (of slightly other parameters), with step
/// halving; iterates until the step is at round-off. True when max |F_k| <= the tolerance.
bool newton_equilibrium(const Robot& robot, const EvaluationOptions& options, const EquilibriumEquations& equations,
                        PlatformPose* pose);

/// A robot with parameter j moved by delta (in the parameter's unit) from the one derived.
using RobotVariation = std::function<Robot(int parameter, double delta)>;

/// dx/dθ at the equilibrium `pose` of `robot`: one column per parameter (steps[j] the central
/// difference's step of parameter j), rows p (m per unit) and, for a rigid platform, the
/// rotation w in the platform frame (rad per unit). False where F_x is singular or a cable's
/// geometry breaks.
bool pose_derivatives(const Robot& robot, const ModelOptions& model, const EquilibriumEquations& equations,
                      const PlatformPose& pose, const RobotVariation& vary, const std::vector<double>& steps,
                      Eigen::MatrixXd* dx);

}  // namespace cdpr::core
