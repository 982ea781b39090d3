#pragma once
// The tension distribution of a redundant robot (docs/compensation.md): tensions t with
// A t = w between a lower and an upper bound, where A (n x m, m > n) is the structure
// matrix and w the wrench the cables must hold. The solution is not unique; the rule is
// Pott's improved closed-form force distribution (A. Pott, "An improved force distribution
// algorithm for over-constrained cable-driven parallel robots", Computational Kinematics
// 2014), the one CASPR ships as its closed-form solver:
//   t = t_m + A^+ (w - A t_m),  t_m = (lower + upper) / 2,
// and, while a tension is out of bounds, the one furthest out is fixed at its bound and the
// rest solved again, down to a square system. That rule can miss a distribution that exists;
// then the minimum-norm distribution within the bounds (min ||t|| subject to A t = w and the
// bounds) is taken, found exactly.

#include <Eigen/Core>
#include <string>

#include "core/support/enum_names.hpp"

namespace cdpr::core {

enum class DistributionMethod {
  kClosedForm,   ///< Pott's improved closed form found it
  kMinimumNorm,  ///< the fallback: the minimum-norm distribution within the bounds
  kInfeasible,   ///< no distribution within the bounds holds the wrench
};

inline constexpr auto kDistributionMethodNames =
    enum_names(std::pair{DistributionMethod::kClosedForm, "closed-form"},
               std::pair{DistributionMethod::kMinimumNorm, "minimum-norm"},
               std::pair{DistributionMethod::kInfeasible, "infeasible"});
static_assert(kDistributionMethodNames.complete(), "name every DistributionMethod in kDistributionMethodNames");

inline std::string to_string(DistributionMethod method) { return kDistributionMethodNames.name(method); }

struct ForceDistribution {
  DistributionMethod method = DistributionMethod::kInfeasible;
  Eigen::VectorXd tensions;   ///< N, one per column of A (the least-squares ones when infeasible)
  double residual = 0.0;      ///< ||A t - w||
  bool feasible() const { return method != DistributionMethod::kInfeasible; }
};

/// Tensions within [lower, upper] holding `wrench` (see the header). The bounds are met to
/// 1e-9 (|upper| + 1) and the wrench to 1e-11 (||w|| + 1): beyond that the result is kInfeasible.
/// @throws std::invalid_argument when the bounds are not finite or lower > upper, when A has
///         fewer columns than rows, or when the exact fallback would enumerate more than a
///         million active sets (a redundancy above about 8).
ForceDistribution distribute_forces(const Eigen::MatrixXd& structure, const Eigen::VectorXd& wrench, double lower,
                                    double upper);

/// Pott's improved closed form alone: kInfeasible where it finds nothing.
ForceDistribution closed_form_distribution(const Eigen::MatrixXd& structure, const Eigen::VectorXd& wrench,
                                           double lower, double upper);

/// The minimum-norm distribution within the bounds alone, by enumerating the active sets of
/// the bounds in A's null space (the optimum of a strictly convex problem is the minimum-norm
/// point of its active constraints, at most m - n of them independent).
ForceDistribution minimum_norm_distribution(const Eigen::MatrixXd& structure, const Eigen::VectorXd& wrench,
                                            double lower, double upper);

}  // namespace cdpr::core
