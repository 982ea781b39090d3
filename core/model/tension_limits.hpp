#pragma once
// The tension limits of an every-cable equilibrium (MODEL.md §8-9), in one place: the
// solvers classify their equilibria with them, and the fast index applies them to
// interpolated tensions.

#include <algorithm>
#include <iterator>

#include "core/model/model_options.hpp"
#include "core/model/set_status.hpp"
#include "core/robot/robot.hpp"

namespace cdpr::core {

/// The least tension feasibility and planning ask for, N: the larger of the robot's (CASPR's
/// force_min) and the options' (--min-tension).
inline double minimum_tension(const Robot& robot, const ModelOptions& model) {
  return std::max(robot.cable.min_tension, model.min_tension);
}

/// kOverTension when a tension exceeds T_a; for a rigid platform (`rigid`), kSlack when one
/// is below options.min_tension or, under --strict, is 0 (a point mass on every cable has a
/// slack cable as part of its equilibrium); else kConverged. `tensions`: any range of doubles.
template <typename Tensions>
SetStatus tension_limits_status(const Robot& robot, const ModelOptions& model, bool rigid, const Tensions& tensions) {
  const auto [lowest, highest] = std::minmax_element(std::begin(tensions), std::end(tensions));
  if (*highest > robot.cable.max_tension) return SetStatus::kOverTension;
  // A rigid platform: the larger of the robot's and the options' minimum; a point mass on every
  // cable has slack cables in its equilibrium, and only the robot's own t_min (CASPR's force_min).
  const double t_min = rigid ? minimum_tension(robot, model) : robot.cable.min_tension;
  if (t_min > 0.0 && *lowest < t_min) return SetStatus::kSlack;
  if (rigid && model.strict && *lowest <= 0.0) return SetStatus::kSlack;
  return SetStatus::kConverged;
}

}  // namespace cdpr::core
