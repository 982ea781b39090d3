#pragma once
// The elastic equilibrium of a rigid platform (MODEL.md §9): every cable elastic and unable
// to push, the winches paying out the standard lengths of the desired pose (p_des, R_des),
// the platform at rest where the cables' forces and moments balance its weight. Six
// equations in the position p and a local rotation (core/rigid/rigid_problem.hpp), solved by
// Newton's method on the potential energy (core/rigid/rigid_energy_newton.hpp), with
// Levenberg-Marquardt on the residual (Ceres TinySolver) and a BFGS descent of the energy as
// fallbacks.

#include <string>
#include <vector>

#include "core/model/commanded_lengths.hpp"
#include "core/three_cable/point_evaluation.hpp"
#include "core/rigid/rigid_energy_newton.hpp"
#include "core/rigid/rigid_problem.hpp"

namespace cdpr::core {

struct RigidResult {
  SetStatus status = SetStatus::kNotConverged;  ///< kConverged is feasible
  Vec3 p_des = Vec3::Zero();
  Mat3 R_des = Mat3::Identity();
  Vec3 p = Vec3::Zero();          ///< the equilibrium's reference point, m
  Mat3 R = Mat3::Identity();      ///< its orientation
  double error = 0.0;             ///< ||p - p_des||, m
  double orientation_error = 0.0; ///< angle of R_des^T R, rad
  std::vector<double> tensions;   ///< N, in cable order, 0 for a slack cable
  std::vector<int> slack;         ///< 0-based numbers of the slack cables
  double force_residual = 0.0;    ///< ||F||, N
  double moment_residual = 0.0;   ///< ||M||, N m
  /// Smallest eigenvalue of the stiffness (minus the symmetric part of the wrench's
  /// Jacobian; the Hessian of the potential energy for SR, none and exact DR), N/m and N m/rad
  /// mixed; a point-mass platform (every b_i = 0, c = 0) has only its position block.
  double min_stiffness_eigenvalue = 0.0;
  int iterations = 0;
  bool feasible() const { return status == SetStatus::kConverged; }
};

/// How the wrench's Jacobian is found: analytic (the default), by Jets, or by forward
/// differences (the open-source WireX library's method, for the benchmark).
enum class RigidJacobian { kAnalytic, kJets, kForwardDifferences };

inline constexpr auto kRigidJacobianNames =
    enum_names(std::pair{RigidJacobian::kAnalytic, "analytic"}, std::pair{RigidJacobian::kJets, "jets"},
               std::pair{RigidJacobian::kForwardDifferences, "forward-differences"});
static_assert(kRigidJacobianNames.complete(), "name every RigidJacobian in kRigidJacobianNames");

inline std::string to_string(RigidJacobian method) { return kRigidJacobianNames.name(method); }

/// A neighbour's equilibrium to start from (a warm start): the pose its offset from its own
/// desired pose gives at this one. The warm answer stands only when it is feasible, lies
/// within `reach` of `p` and kWarmTurn of `R`, and no taut cable's tension is below
/// kWarmTautShare of the platform's weight; otherwise the pose is solved cold (from p_des)
/// and the cold answer stands. One command can have two equilibria that differ in which
/// cables are slack (the platform swung onto other cables); they meet where a taut cable's
/// tension passes through zero, and a start on the other one moves further or fails.
struct RigidStart {
  Vec3 p = Vec3::Zero();
  Mat3 R = Mat3::Identity();
  double reach = 0.0;  ///< m
};

/// How far a warm solve may turn from its start's orientation before the pose is solved cold,
/// rad: the neighbours' orientation errors differ by milliradians, another branch by tenths.
inline constexpr double kWarmTurn = 0.05;
/// The neighbours' distance counted in a rigid warm start's reach at most, m (the grids'
/// neighbours, studies::kWarmNeighbour): the reach is kWarmReach plus it.
inline constexpr double kWarmReachDistance = 0.25;
/// The least tension of a taut cable in a warm answer that stands, as a share of the weight
/// m g: CoGiRo's two equilibria of one command had a taut cable at 0.05 N (of 981 N).
inline constexpr double kWarmTautShare = 0.01;

/// The equilibrium for the lengths commanded at (p_des, R_des), solved from the desired pose
/// (or the first pose below it with enough taut cables) and lower, until one converges.
/// Status: kInaccessible when a cable's geometry breaks, the platform's reference point is
/// not below every pulley or outside the frame, or the equilibrium found is on another branch
/// (turned by more than 0.5 rad from the desired orientation: a platform turned over); kNotConverged when the wrench residual stays
/// above kWrenchTolerance (or the round-off of very stiff cables, RigidProblem); kOverTension when a tension exceeds T_a; kSlack when a tension
/// is below the minimum tension (options.model.min_tension) or, under --strict, is 0;
/// kUnstable when the stiffness is not positive definite.
/// With `commanded`, the winches pay out those lengths instead (compensation), and the solves
/// start from p_des + commanded->start_offset. With `warm` (the standard command and straight
/// cables only; catenaries start cold), Newton starts there first, as RigidStart says.
/// @throws std::invalid_argument for rigid cables (the lengths over-determine the pose), both
///         `commanded` and `warm`, an
///         orientation with |pitch| >= 90 degrees, p_des outside the frame, or commanded
///         lengths that are not one finite positive length per cable.
RigidResult solve_rigid_platform(const Robot& robot, const Vec3& p_des, const Mat3& R_des,
                                 const EvaluationOptions& options, RigidJacobian method = RigidJacobian::kAnalytic,
                                 const CommandedLengths* commanded = nullptr, const RigidStart* warm = nullptr);

class Frame;

/// The wrench's Jacobian d[F; R^T M]/d(p, w) at an evaluated pose (w = 0) by `method`: from
/// its cables (analytic), by Jets (and for the exact DR, whose iterates keep no cables), or
/// by forward differences from its residual (six more evaluations of the wrench).
Mat6 rigid_wrench_jacobian(const RigidProblem& problem, RigidJacobian method, const EnergyIterate& at);

/// The smallest eigenvalue of the stiffness, minus the symmetric part of the wrench's Jacobian J
/// (d[F; R^T M]/d(p, w)); a point-mass platform (every b_i = 0, c = 0) has only its position block.
double smallest_stiffness_eigenvalue(const Robot& robot, const Mat6& J);

/// Sets the result's pose, its errors from (p_des, R_des), the residuals of `wrench` ([F; R^T M];
/// infinite where not `valid`) and the iterations: what every rigid solver reports alike.
void set_rigid_pose(const Vec3& p, const Mat3& R, const Vec6& wrench, bool valid, int iterations, RigidResult* result);

/// The status of an equilibrium reached (result's p, R, R_des, tensions and stiffness set):
/// kInaccessible where the solve is not valid, the reference point is not below every pulley
/// or outside the frame, or the platform is turned by more than 0.5 rad from R_des;
/// kNotConverged above `tolerance`; then the tension limits and the stiffness.
SetStatus rigid_status(const Robot& robot, const Frame& frame, const ModelOptions& model, bool valid, double residual,
                       double tolerance, const RigidResult& result);

}  // namespace cdpr::core
