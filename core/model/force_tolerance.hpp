#pragma once
// When a point mass's force balance is solved: the every-cable model's and the catenaries'.

namespace cdpr::core {

/// Force residual below which the equilibrium is converged, N.
constexpr double kForceTolerance = 1e-7;

}  // namespace cdpr::core
