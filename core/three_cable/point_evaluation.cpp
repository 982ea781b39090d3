#include "core/three_cable/point_evaluation.hpp"

#include <stdexcept>

#include "core/three_cable/catenary_set.hpp"
#include "core/three_cable/straight_set.hpp"

namespace cdpr::core {

SetResult evaluate_set(const Robot& robot, const CableSet& set, const Vec3& p_des,
                       const Vec3& start, const EvaluationOptions& options) {
  return evaluate_problem(robot, make_degm_problem(robot, set, p_des, options.model), p_des, start, options);
}

SetResult evaluate_problem(const Robot& robot, const DegmProblem& problem, const Vec3& p_des,
                           const Vec3& start, const EvaluationOptions& options) {
  switch (options.model.cable_shape) {
    case CableShape::kStraight: return evaluate_straight_set(robot, problem, p_des, start, options);
    case CableShape::kCatenary: return evaluate_catenary_set(robot, problem, p_des, start, options);
  }
  throw std::logic_error("evaluate_problem: unknown cable shape");
}

PointResult evaluate_point(const Robot& robot, const Vec3& p_des,
                           const EvaluationOptions& options) {
  require_inside_frame(robot, p_des);
  PointResult point;
  evaluate_point(robot, p_des, options, &point);
  return point;
}

namespace {

// Every candidate set at p_des solved by `solve(set)`, and the feasible one of smallest error.
template <typename SolveSet>
void choose_candidate(const Robot& robot, const Vec3& p_des, PointResult* point, SolveSet&& solve) {
  point->p_des = p_des;
  point->candidates.clear();  // keeps its capacity
  point->best = -1;
  for_each_candidate_set(robot, p_des, [&](const CableSet& set) {
    point->candidates.push_back(solve(set));
    const SetResult& added = point->candidates.back();
    if (better_candidate(added, point->best < 0 ? nullptr : &point->candidates[point->best])) {
      point->best = static_cast<int>(point->candidates.size()) - 1;
    }
  });
}

}  // namespace

void evaluate_point(const Robot& robot, const Vec3& p_des, const EvaluationOptions& options,
                    PointResult* point) {
  choose_candidate(robot, p_des, point,
                   [&](const CableSet& set) { return evaluate_set(robot, set, p_des, p_des, options); });
}

namespace {

const SetResult* feasible_in(const std::vector<SetResult>& candidates, const CableSet& set) {
  for (const SetResult& c : candidates) {
    if (c.set == set) return c.feasible() ? &c : nullptr;
  }
  return nullptr;
}

}  // namespace

void evaluate_point_from(const Robot& robot, const Vec3& p_des, const EvaluationOptions& options,
                         const Neighbour& neighbour, const Neighbour& second, PointResult* point) {
  const double reach = kWarmReach + (p_des - neighbour.p_des).norm();
  choose_candidate(robot, p_des, point, [&](const CableSet& set) {
    if (const SetResult* near = feasible_in(*neighbour.candidates, set)) {
      Vec3 displacement = near->p - neighbour.p_des;
      if (const SetResult* far = second.candidates ? feasible_in(*second.candidates, set) : nullptr) {
        displacement += displacement - (far->p - second.p_des);
      }
      const Vec3 start = p_des + displacement;
      SetResult warm = evaluate_set(robot, set, p_des, start, options);
      if (warm.feasible() && (warm.p - start).norm() <= reach) return warm;
    }
    return evaluate_set(robot, set, p_des, p_des, options);
  });
}

PointResult evaluate_point_with_lengths(const Robot& robot, const Vec3& p_des, const std::vector<double>& commanded,
                                        const EvaluationOptions& options, const Vec3& start_offset) {
  PointResult point;
  choose_candidate(robot, p_des, &point, [&](const CableSet& set) {
    const Vec3 lengths(commanded[static_cast<std::size_t>(set[0])], commanded[static_cast<std::size_t>(set[1])],
                       commanded[static_cast<std::size_t>(set[2])]);
    return evaluate_problem(robot, make_degm_problem_with_lengths(robot, set, lengths, options.model), p_des,
                            p_des + start_offset, options);
  });
  return point;
}

namespace {

// Lower is more telling.
int failure_rank(SetStatus status) {
  switch (status) {
    case SetStatus::kOverTension: return 0;
    case SetStatus::kSlack: return 1;
    case SetStatus::kUnstable: return 2;
    case SetStatus::kNotConverged: return 2;
    case SetStatus::kInaccessible: return 3;
    case SetStatus::kNoTensions: return 3;
    case SetStatus::kConverged: return -1;
  }
  return 4;  // not reached: the switch is exhaustive
}

}  // namespace

int reported_candidate(const PointResult& point) {
  int reported = point.best;
  if (reported >= 0) return reported;
  for (std::size_t i = 0; i < point.candidates.size(); ++i) {
    if (reported < 0 || failure_rank(point.candidates[i].status) < failure_rank(point.candidates[reported].status)) {
      reported = static_cast<int>(i);
    }
  }
  return reported;
}

}  // namespace cdpr::core
