#pragma once

#include <Eigen/Core>

namespace cdpr::doe {

/// Lenth's method for the effects of an unreplicated two-level plan (Lenth 1989).
struct LenthResult {
  double s0 = 0.0;                  ///< 1.5 * median |effect|
  double pse = 0.0;                 ///< pseudo standard error
  double degrees_of_freedom = 0.0;  ///< d = m / 3
  double t_me = 0.0;                ///< t_{1 - alpha/2, d}
  double t_sme = 0.0;               ///< t_{gamma, d}, gamma = (1 + (1 - alpha)^{1/m}) / 2
  double me = 0.0;                  ///< margin of error t_me * PSE
  double sme = 0.0;                 ///< simultaneous margin of error t_sme * PSE
};

/// Lenth's PSE, ME and SME of m effects:
///   s0 = 1.5 median|c_j|,  PSE = 1.5 median{ |c_j| : |c_j| < 2.5 s0 },
///   ME = t_{1-alpha/2, m/3} PSE,  SME = t_{gamma, m/3} PSE.
/// When more than half the effects are exactly 0 no effect lies below 2.5 s0 = 0; then
/// PSE, ME and SME are 0.
/// @throws std::invalid_argument if effects is empty or holds a non-finite value, or
///         alpha is not in (0, 1).
LenthResult lenth_analysis(const Eigen::VectorXd& effects, double alpha = 0.05);

}  // namespace cdpr::doe
