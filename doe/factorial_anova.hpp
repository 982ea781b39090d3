#pragma once

#include <string>
#include <vector>

#include <Eigen/Core>

#include "doe/anova.hpp"
#include "doe/factorial_plan.hpp"

namespace cdpr::doe {

/// A residual whose root mean square per observation is at most this fraction of the
/// largest |response| is rounding noise: factorial_anova treats its mean square as zero.
inline constexpr double kZeroResidualRelative = 1e-12;

/// ANOVA of a balanced complete factorial with the model "every main effect and every
/// two-factor interaction".
struct FactorialAnova {
  /// Main effects in factor order ("A", "B", ...), then the two-factor interactions in
  /// the order A:B, A:C, ..., B:C, ... (labels as doe::effect_label). A factor with L
  /// levels has L - 1 degrees of freedom, an interaction the product of its factors'.
  std::vector<AnovaRow> terms;
  /// "residual": total minus the model, i.e. the interactions of three or more factors
  /// pooled with the replicate error. F and p are NaN.
  AnovaRow residual;
  /// "total": about the grand mean, N - 1 degrees of freedom (N = runs x replicates).
  AnovaRow total;
  /// Empty when every term has its F and p; otherwise why they are all NaN: the residual
  /// has 0 degrees of freedom (its mean square is then NaN too) or a zero mean square
  /// (see kZeroResidualRelative).
  std::string no_f_test_reason;
};

/// Sums of squares of a balanced complete factorial with any level counts (e.g. a
/// 3 x 2 x 2 full_factorial): with ybar the grand mean, ybar_a the mean of the
/// observations at level a of factor i, ybar_ab those at levels (a, b) of factors (i, j),
///   SS_i  = sum over observations of (ybar_a - ybar)^2,
///   SS_ij = sum over observations of (ybar_ab - ybar_a - ybar_b + ybar)^2,
///   SS_residual = sum of (y - fitted)^2 = SS_total - sum of the model SS,
/// F = MS_term / MS_residual and p = f_survival(F, df_term, df_residual).
/// @param responses runs x replicates (one column per replicate), rows in the plan's row
///        order; one column for an unreplicated plan.
/// @throws std::invalid_argument if the plan is not a complete factorial (every level
///         combination exactly once, in any order), the row count differs from the run
///         count, there are no columns, or a value is not finite.
FactorialAnova factorial_anova(const FactorialPlan& plan, const Eigen::MatrixXd& responses);

}  // namespace cdpr::doe
