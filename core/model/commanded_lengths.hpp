#pragma once
// Lengths a controller commands instead of the standard ones (compensation,
// docs/compensation.md), for the every-cable solvers.

#include <vector>

#include "core/cable/cable_law.hpp"
#include "core/robot/robot.hpp"

namespace cdpr::core {

struct CommandedLengths {
  std::vector<double> lengths;       ///< commanded, m, one per cable in cable order (+ offset: unstretched)
  /// The solves start from p_des + start_offset (and below it), so that a command whose
  /// equilibrium is p_des is found by the solver, not given to it.
  Vec3 start_offset = Vec3::Zero();
};

/// Every length finite and positive, one per cable.
/// @throws std::invalid_argument naming the first length that is not.
void require_commanded_lengths(const CommandedLengths& commanded, int cables);

/// Replaces a problem's unstretched lengths (EveryCableProblem, RigidProblem) by the commanded
/// ones plus each cable's length offset, and the cable laws at those lengths with them.
template <typename Problem>
void use_commanded_lengths(const Robot& robot, const CommandedLengths& commanded, Problem* problem) {
  require_commanded_lengths(commanded, robot.cable_count());
  problem->L0 = commanded.lengths;
  for (int i = 0; i < robot.cable_count(); ++i) {
    const auto k = static_cast<std::size_t>(i);
    problem->L0[k] += robot.length_offset(i);
    problem->laws[k] = robot.cable_law(i).at_length(problem->L0[k]);
  }
}

}  // namespace cdpr::core
