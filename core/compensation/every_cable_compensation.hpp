#pragma once
// Compensated commands of redundant robots (docs/compensation.md): a point mass on every cable
// (--cables all, MODEL.md §8) or a rigid platform (§9). With more cables than the platform
// has degrees of freedom the tensions at the desired pose are not unique; they are chosen by
// Pott's improved closed-form distribution between the minimum tension (--min-tension) and
// T_a (kept 1e-6 N inside both, so that the solved tensions meet the limits whatever the
// rounding, and no cable is planned at exactly 0 N), with the minimum-norm fallback (core/math/force_distribution.hpp), and each length is the
// one that stretches to the cable's path under its tension:
//   L0_i = L_TE,i(B_i) / (1 + t_i / (E_i S)),  B_i = p_des + R_des b_i,
// so the desired pose is an equilibrium of the every-cable model with these lengths.

#include <vector>

#include "core/math/force_distribution.hpp"
#include "core/rigid/rigid_equilibrium.hpp"

namespace cdpr::core {

/// The structure matrix A and the wrench w of the equilibrium A t = w at a pose: for a point
/// mass A's columns are the directions u_Ei and w = (0, 0, -M g); for a rigid platform they
/// are (u_Ei, (R b_i) x u_Ei) and w = (W, (R c) x W), W = (0, 0, -M g).
struct Statics {
  bool valid = false;              ///< every cable's geometry valid at the pose
  Eigen::MatrixXd structure;       ///< 3 x m (point mass) or 6 x m (rigid platform)
  Eigen::VectorXd wrench;
  std::vector<double> path;        ///< L_TE,i, m
};

Statics every_cable_statics(const Robot& robot, const Vec3& p, const Mat3& R, bool exact_dr);

/// The compensated command of every cable at (p_des, R_des).
struct EveryCableCommand {
  bool valid = false;               ///< every cable's geometry valid at the desired pose
  double lower = 0.0, upper = 0.0;  ///< the tension bounds, N (planned 1e-6 N inside them)
  ForceDistribution distribution;   ///< the planned tensions, N, in cable order
  std::vector<double> standard;     ///< L_TS,i at the desired pose, m
  /// The command, m: L0_i less the cable's length offset; empty unless the distribution is feasible.
  std::vector<double> compensated;
  bool holds() const { return valid && distribution.feasible(); }
};

/// The command at (p_des, R_des) (R_des is ignored for a point mass). Rigid cables
/// (model.elastic false) are commanded their paths.
/// @throws std::invalid_argument as require_straight_compensation (catenary cables).
/// @pre the robot is valid and p_des inside its frame.
EveryCableCommand compensate_every_cable(const Robot& robot, const Vec3& p_des, const Mat3& R_des, const ModelOptions& model);

/// A command and the equilibria of the every-cable model (MODEL.md §8 for a point mass, §9
/// for a rigid platform) with the standard and with the compensated lengths.
struct EveryCableCompensation {
  EveryCableCommand command;
  RigidResult standard;     ///< with the standard lengths
  RigidResult compensated;  ///< with the compensated lengths (kInaccessible when there are none)
  bool feasible() const { return command.holds() && compensated.feasible(); }
};

/// The every-cable equilibrium with commanded lengths: solve_rigid_platform for a rigid
/// platform, solve_every_cable for a point mass (R = I, no moment in the result).
RigidResult solve_with_every_cable(const Robot& robot, const Vec3& p_des, const Mat3& R_des, const EvaluationOptions& options,
                              const CommandedLengths* commanded);

/// Compensates and solves both commands; the compensated solve starts from
/// p_des + start_offset. A point mass is solved by solve_every_cable (R = I in the result).
/// @throws std::invalid_argument for rigid cables (the every-cable models need elastic ones),
///         p_des not finite or outside the frame, or an invalid desired orientation.
EveryCableCompensation compensate_every_cable_point(const Robot& robot, const Vec3& p_des, const Mat3& R_des,
                                                 const EvaluationOptions& options,
                                                 const Vec3& start_offset = Vec3::Zero());

}  // namespace cdpr::core
