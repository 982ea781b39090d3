#pragma once

#include <string>
#include <vector>

#include <Eigen/Core>

#include "doe/fractional_plan.hpp"

namespace cdpr::doe {

/// One line of an ANOVA table. f_value and p_value are NaN on the error and total lines.
struct AnovaRow {
  std::string source;
  double sum_of_squares = 0.0;
  int degrees_of_freedom = 0;
  double mean_square = 0.0;
  double f_value = 0.0;
  double p_value = 0.0;
};

/// ANOVA of a replicated two-level plan with the saturated model.
struct AnovaTable {
  std::vector<AnovaRow> effects;  ///< one per alias-chain leader, 1 df each, table order
  AnovaRow pure_error;            ///< replicate scatter about the run means, n (r - 1) df
  AnovaRow total;                 ///< about the grand mean, n r - 1 df
};

/// ANOVA with pure (replicate) error: SS_effect = N effect^2 / 4 (N = n r observations),
/// SS_error = sum (y - run mean)^2, F = MS_effect / MS_error, p = P(F(1, n(r-1)) > F).
/// If MS_error is 0, F is +inf (p = 0) or, for a zero effect, NaN (p NaN).
/// @param responses runs x replicates, rows in standard order.
/// @throws std::invalid_argument if the row count differs from the run count, there are
///         fewer than 2 replicates, or a value is not finite.
AnovaTable anova(const FractionalPlan& plan, const Eigen::MatrixXd& responses);

}  // namespace cdpr::doe
