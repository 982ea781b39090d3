#pragma once
// Compensated commands (docs/compensation.md): the unstretched lengths that put the platform
// at p_des under the extended model, instead of the standard lengths of MODEL.md §4. For a
// set of three active cables the tensions are those of the statics at p_des (§4, with the
// extended model's directions u_E), and each length is the one that stretches to the path:
//   L0_i = L_TE,i(p_des) / (1 + t_i / (E_i S)),
// so p_des is a root of that set's DEGM_E (§5). Point-mass robots with the paper's
// three-cable model; redundant robots (--cables all, rigid platforms) are not handled here.

#include <vector>

#include "core/three_cable/point_evaluation.hpp"

namespace cdpr::core {

/// Compensated lengths are computed for straight cables (L_TE over the straight path); with
/// catenaries (docs/sag.md) they would not put the platform at p_des, so they are refused.
/// @throws std::invalid_argument naming --cable-model catenary.
void require_straight_compensation(const ModelOptions& model);

/// The compensated command of one three-cable set at p_des.
struct CompensatedSet {
  CableSet set{};
  bool valid = false;          ///< every tangent construction valid at p_des and the statics solvable
  Vec3 standard = Vec3::Zero();     ///< L_TS,i(p_des), m, in set order
  /// The command, m: L0_i less the cable's length offset (NaN when not valid).
  Vec3 compensated = Vec3::Zero();
  Vec3 tensions = Vec3::Zero();     ///< of the statics at p_des, N
  /// Valid, every tension in [0, T_a] (to kZeroTension): the set can hold the platform at
  /// p_des. A zero tension is allowed: on a diagonal of CDPR4 every candidate set has a cable
  /// the statics leave at exactly 0 N (to rounding), and that cable is then commanded taut.
  bool holds(double max_tension) const;
  /// Rounding of the statics, N: a tension above -kZeroTension is taken as 0, not as a push.
  static constexpr double kZeroTension = 1e-6;
};

/// L0 of `set` at p_des (see the header). Rigid cables (options.elastic false) give L_TE.
/// @throws std::invalid_argument as require_straight_compensation.
/// @pre the robot is valid and p_des is inside its frame.
CompensatedSet compensate_set(const Robot& robot, const CableSet& set, const Vec3& p_des, const ModelOptions& options);

/// Every candidate set at p_des (MODEL.md §5), its compensated command and the pose the
/// extended model reaches with it, and the set a controller commands.
struct CompensationResult {
  Vec3 p_des = Vec3::Zero();
  std::vector<CompensatedSet> commands;  ///< one per candidate set, in candidate order
  std::vector<SetResult> reached;        ///< DEGM_E with each compensated command
  /// The commanded set: of those that hold (CompensatedSet::holds) and with which the model's
  /// equilibrium is feasible (reached: the low branch, --strict), the one whose smallest
  /// tension is largest (farthest from a slack cable); -1 when there is none.
  int chosen = -1;
  /// A set is commanded (it is one whose equilibrium is feasible).
  bool feasible() const { return chosen >= 0; }
};

/// Compensates every candidate set and solves DEGM_E with each command. The solver starts
/// from `start_offset` away from p_des, so that reaching p_des is the solver's finding and not
/// its starting point (the tests use the standard command's error; 0 starts at p_des).
/// @throws std::invalid_argument when p_des is not finite or outside the frame.
CompensationResult compensate_point(const Robot& robot, const Vec3& p_des, const EvaluationOptions& options,
                                    const Vec3& start_offset = Vec3::Zero());

}  // namespace cdpr::core
