#pragma once
// The full second-order model of a response in coded factors x (MODEL: y = b0 + sum b_i x_i +
// sum b_ii x_i^2 + sum_{i<j} b_ij x_i x_j), fitted by least squares, with its standard errors,
// R^2, the ANOVA with lack of fit from replicated runs, and the residuals; its canonical
// analysis (stationary point, eigenvalues and eigenvectors of B, and what it is); the
// optimum inside a box; and, for two factors, the line of optima (the best x2 for each x1).
// As R's rsm (SO() models, canonical()). Knows nothing about robots.

#include <Eigen/Core>
#include <string>
#include <vector>

#include "doe/anova.hpp"

namespace cdpr::doe {

struct SecondOrderFit {
  std::vector<std::string> factors;  ///< names, for the term labels
  /// "(Intercept)", "A", "B", ..., "A^2", "B^2", ..., "A:B", "A:C", ...: in this order.
  std::vector<std::string> terms;
  Eigen::VectorXd coefficients;    ///< coded units, one per term
  Eigen::VectorXd standard_errors;  ///< sqrt(sigma^2 (X'X)^-1)_jj; NaN without residual degrees of freedom
  double r_squared = 0.0, adjusted_r_squared = 0.0;
  double sigma = 0.0;               ///< residual standard deviation
  AnovaRow regression, residual, total;
  /// Split of the residual where some runs are replicated (pure error) and the model has
  /// fewer parameters than distinct runs (lack of fit); degrees of freedom 0 otherwise.
  AnovaRow lack_of_fit, pure_error;
  Eigen::VectorXd fitted, residuals;  ///< per run

  int k() const { return static_cast<int>(factors.size()); }
  /// b: the first-order coefficients.
  Eigen::VectorXd linear() const;
  /// B: the symmetric matrix with b_ii on the diagonal and b_ij / 2 off it, so that
  /// y = b0 + x'b + x'Bx.
  Eigen::MatrixXd quadratic() const;
  double predict(const Eigen::VectorXd& x) const;
};

/// The least-squares fit of y on the coded runs (runs x k).
/// @throws std::invalid_argument for fewer runs than terms, a non-finite value, a rank-deficient
///         design (the terms cannot all be estimated from these runs), or names that do not
///         match the columns.
SecondOrderFit fit_second_order(const Eigen::MatrixXd& coded, const Eigen::VectorXd& y,
                                const std::vector<std::string>& factors);

/// Refuses, before any run, coded runs that cannot estimate every term of the model.
/// @throws std::invalid_argument naming the rank and the remedy (three levels, centre points).
void require_second_order_design(const Eigen::MatrixXd& coded);

enum class StationaryKind { kMinimum, kMaximum, kSaddle, kRidge };
/// "minimum", "maximum", "saddle point", "ridge".
std::string to_string(StationaryKind kind);

struct CanonicalAnalysis {
  Eigen::VectorXd stationary_point;  ///< x_s = -B^-1 b / 2, coded (NaN where B is singular)
  double stationary_value = 0.0;     ///< y(x_s)
  Eigen::VectorXd eigenvalues;       ///< of B, ascending
  Eigen::MatrixXd eigenvectors;      ///< columns, in the eigenvalues' order
  StationaryKind kind = StationaryKind::kSaddle;
};

/// The canonical analysis of the fit. An eigenvalue smaller than `ridge` times the largest
/// |eigenvalue| counts as zero: the surface is then a ridge (a line or plane of near-optima).
CanonicalAnalysis canonical_analysis(const SecondOrderFit& fit, double ridge = 1e-3);

struct BoxOptimum {
  Eigen::VectorXd x;  ///< coded
  double value = 0.0;
  bool interior = false;  ///< the stationary point itself, inside the box
};

/// The smallest (or, with maximise, largest) fitted value over the box lo <= x <= hi (coded),
/// exactly: the stationary point of every face of the box (each coordinate free or at a bound)
/// where it lies on that face, and the vertices. @throws std::invalid_argument for lo > hi.
BoxOptimum box_optimum(const SecondOrderFit& fit, bool maximise, const Eigen::VectorXd& lo, const Eigen::VectorXd& hi);

/// For two factors: the best x2 in [lo2, hi2] for each of n values of x1 in [lo1, hi1], and
/// the least-squares line x2 = intercept + slope x1 through them (coded units).
struct LineOfOptima {
  std::vector<double> x1, x2, value;
  double intercept = 0.0, slope = 0.0;
};
/// @throws std::invalid_argument unless the fit has two factors and n >= 2.
LineOfOptima line_of_optima(const SecondOrderFit& fit, bool maximise, double lo1, double hi1, double lo2, double hi2,
                            int n = 41);

}  // namespace cdpr::doe
