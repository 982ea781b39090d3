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

/// kOverTension when a tension exceeds T_a; for a rigid platform (`rigid`), kSlack when one
/// is below options.min_tension or, under --strict, is 0 (a point mass on every cable has a
/// slack cable as part of its equilibrium); else kConverged. `tensions`: any range of doubles.
template <typename Tensions>
SetStatus tension_limits_status(const Robot& robot, const ModelOptions& model, bool rigid, const Tensions& tensions) {
  const auto [lowest, highest] = std::minmax_element(std::begin(tensions), std::end(tensions));
  if (*highest > robot.cable.max_tension) return SetStatus::kOverTension;
  if (rigid && (*lowest < model.min_tension || (model.strict && *lowest <= 0.0))) return SetStatus::kSlack;
  return SetStatus::kConverged;
}

}  // namespace cdpr::core
