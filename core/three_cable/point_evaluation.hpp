#pragma once
// One desired pose: every candidate set solved, checked for feasibility (MODEL.md §6), and
// the smallest pose error among the feasible ones chosen (§5).

#include <string>
#include <vector>

#include "core/math/rotation.hpp"
#include "core/model/evaluation_options.hpp"
#include "core/model/set_status.hpp"
#include "core/three_cable/cable_sets.hpp"
#include "core/three_cable/set_result.hpp"
#include "core/three_cable/degm_solver.hpp"

namespace cdpr::core {

struct PointResult {
  Vec3 p_des = Vec3::Zero();
  std::vector<SetResult> candidates;
  int best = -1;  ///< index into candidates of the chosen set, -1 when none is feasible
  bool feasible() const { return best >= 0; }
  const SetResult& chosen() const { return candidates.at(static_cast<std::size_t>(best)); }
};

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

/// evaluate_point warm-started from a neighbour's candidates (solved at neighbour_p_des): each
/// set the neighbour solved feasibly starts from p_des plus the neighbour's displacement for
/// that set. The warm solution stands only when it is feasible and lies within
/// kWarmReach + |p_des - neighbour_p_des| of its start; otherwise the set is solved again from
/// p_des, and the cold answer stands (a warm start that lands on another root near the top
/// corners, or crosses a slack or unstable boundary, moves further or fails). Sets the
/// neighbour did not solve feasibly start cold.
/// With `second` (the neighbour's own neighbour, one step further along the same line), a set
/// both solved feasibly starts from the displacement extrapolated linearly from the two.
struct Neighbour {
  const std::vector<SetResult>* candidates = nullptr;
  Vec3 p_des = Vec3::Zero();
};
void evaluate_point_from(const Robot& robot, const Vec3& p_des, const EvaluationOptions& options,
                         const Neighbour& neighbour, const Neighbour& second, PointResult* point);

/// Two sets whose errors differ by less are tied, m: the solver's own tolerance (the residual's).
inline constexpr double kErrorTie = 1e-9;

/// `candidate` replaces `chosen` as the point's set: it is feasible and its error is smaller by
/// more than kErrorTie (on a symmetry plane two sets reach the same error but for rounding,
/// and rounding, a warm start's or another compiler's, must not pick the set).
inline bool better_candidate(const SetResult& candidate, const SetResult* chosen) {
  return candidate.feasible() && (!chosen || candidate.error < chosen->error - kErrorTie);
}

/// How far a warm solve may move from its start before the set is solved cold, beyond the
/// distance between the neighbours, m.
inline constexpr double kWarmReach = 0.01;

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
