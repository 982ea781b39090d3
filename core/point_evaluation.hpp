#pragma once
// One desired pose: every candidate set solved, checked for feasibility (MODEL.md §6), and
// the smallest pose error among the feasible ones chosen (§5).

#include <string>
#include <vector>

#include "core/cable_sets.hpp"
#include "core/degm_solver.hpp"
#include "core/rotation.hpp"

namespace cdpr::core {

/// Outcome of one (p_des, set) pair. Only kConverged is feasible.
enum class SetStatus {
  kConverged,     ///< solved on the low branch, geometry valid, tensions within limits
  kNotConverged,  ///< the solver did not reach the residual tolerance
  kInaccessible,  ///< a tangent construction fails, or the solution is not below the pulleys
  kOverTension,   ///< an active tension exceeds T_a
  kSlack,         ///< strict mode: an active tension is <= 0 (rigid platforms: or below the minimum tension)
  kUnstable,      ///< rigid platforms: the equilibrium's stiffness is not positive definite
};

inline constexpr auto kSetStatusNames =
    enum_names(std::pair{SetStatus::kConverged, "converged"}, std::pair{SetStatus::kNotConverged, "not_converged"},
               std::pair{SetStatus::kInaccessible, "inaccessible"}, std::pair{SetStatus::kOverTension, "over_tension"},
               std::pair{SetStatus::kSlack, "slack"}, std::pair{SetStatus::kUnstable, "unstable"});
static_assert(kSetStatusNames.complete(), "name every SetStatus in kSetStatusNames");

/// "converged", "not_converged", "inaccessible", "over_tension", "slack", "unstable".
inline std::string to_string(SetStatus status) { return kSetStatusNames.name(status); }

struct SetResult {
  CableSet set{};
  SetStatus status = SetStatus::kNotConverged;
  int iterations = 0;
  double residual = 0.0;       ///< final max |residual|, m
  Vec3 p = Vec3::Zero();       ///< solved pose, m
  double error = 0.0;          ///< ||p - p_des||, m (eq. 14)
  Vec3 tensions = Vec3::Zero();  ///< N, in set order
  /// The tensions the limits were checked on: `tensions`, or those at p_des with
  /// TensionCheck::kDesiredPose; zero when the set was not solved.
  Vec3 checked_tensions = Vec3::Zero();
  bool feasible() const { return status == SetStatus::kConverged; }
  /// A solved set with a tension <= 0: a cable would push, i.e. go slack, and the platform
  /// would hang from fewer cables (MODEL.md §6). Feasible unless --strict.
  bool pushing() const;
};

struct PointResult {
  Vec3 p_des = Vec3::Zero();
  std::vector<SetResult> candidates;
  int best = -1;  ///< index into candidates of the chosen set, -1 when none is feasible
  bool feasible() const { return best >= 0; }
  const SetResult& chosen() const { return candidates.at(static_cast<std::size_t>(best)); }
};

struct EvaluationOptions {
  ModelOptions model;
  SolverOptions solver;
};

/// The equilibrium holds every cable (a rigid platform, or --cables all): no three-cable set
/// is chosen.
inline bool every_cable_equilibrium(const Robot& robot, const ModelOptions& model) {
  return robot.rigid_platform() || model.cables == CableModel::kAll;
}

/// The desired orientation of every pose: model.orientation for a rigid platform, I for a
/// point mass.
inline Mat3 desired_rotation(const Robot& robot, const ModelOptions& model) {
  return robot.rigid_platform() ? rotation_from_rpy(model.orientation) : Mat3::Identity();
}

/// Solves and classifies one set; the solver starts from `start` (evaluate_point uses p_des).
/// @pre the robot is valid (validate()) and p_des is inside its frame.
SetResult evaluate_set(const Robot& robot, const CableSet& set, const Vec3& p_des,
                       const Vec3& start, const EvaluationOptions& options);

/// The same for a set's problem with any commanded lengths (make_degm_problem_with_lengths):
/// solved from `start`, the error measured from p_des, classified as evaluate_set does; with
/// catenary cables (options.model.cable_shape) by evaluate_catenary_set.
SetResult evaluate_problem(const Robot& robot, const DegmProblem& problem, const Vec3& p_des,
                           const Vec3& start, const EvaluationOptions& options);

/// Evaluates every candidate set at p_des and picks the feasible one of smallest error.
/// Every set is solved from p_des itself, never warm-started from a neighbour: near the top
/// corners DEGM_E has several roots, and a neighbour's offset can lead to another one.
/// @throws std::invalid_argument when p_des is not finite or outside the frame.
PointResult evaluate_point(const Robot& robot, const Vec3& p_des,
                           const EvaluationOptions& options);

/// The same into `point`, reusing its storage (no allocation once it has grown), for the
/// study engine. @pre p_des is inside the frame (checked by the caller, e.g. with a Frame).
void evaluate_point(const Robot& robot, const Vec3& p_des, const EvaluationOptions& options,
                    PointResult* point);

/// evaluate_point for a controller that commands other lengths than the standard ones: every
/// candidate set with its cables' commanded lengths (m, cable order; the unstretched length
/// is each plus its cable's offset), and the feasible set of smallest error; every set is solved
/// from p_des + start_offset.
/// @pre p_des is inside the frame (checked by the caller, e.g. with a Frame).
PointResult evaluate_point_with_lengths(const Robot& robot, const Vec3& p_des, const std::vector<double>& commanded,
                                        const EvaluationOptions& options, const Vec3& start_offset = Vec3::Zero());

/// The candidate a point reports: the chosen set when one is feasible, else the one carrying
/// the most telling failure (over tension, then slack, unstable or not converged, then
/// inaccessible: the tension limit is what bounds the paper's workspaces); -1 without any.
int reported_candidate(const PointResult& point);

}  // namespace cdpr::core
