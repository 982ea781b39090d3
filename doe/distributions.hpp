#pragma once

namespace cdpr::doe {

/// Regularized incomplete beta function I_x(a, b), by Lentz's continued fraction.
/// @throws std::invalid_argument unless a > 0, b > 0 (finite) and 0 <= x <= 1.
double regularized_incomplete_beta(double x, double a, double b);

/// Standard normal CDF Phi(z).
double normal_cdf(double z);
/// Standard normal quantile Phi^-1(p), by bisection.
/// @throws std::invalid_argument unless 0 < p < 1.
double normal_quantile(double p);

/// Student-t CDF with df degrees of freedom (df real, > 0).
/// @throws std::invalid_argument unless df is positive and finite.
double student_t_cdf(double t, double df);
/// Student-t quantile t_{p, df}, by bisection on the upper tail; e.g.
/// student_t_quantile(0.975, 5) = 2.5706.
/// @throws std::invalid_argument unless 0 < p < 1 and df is positive and finite.
double student_t_quantile(double p, double df);

/// F distribution CDF P(F <= f) with (df1, df2) degrees of freedom; 0 for f <= 0.
/// @throws std::invalid_argument unless df1, df2 are positive and finite.
double f_cdf(double f, double df1, double df2);
/// Upper tail P(F > f), computed directly (accurate for small p-values).
/// @throws std::invalid_argument unless df1, df2 are positive and finite.
double f_survival(double f, double df1, double df2);
/// F quantile F_{p; df1, df2}, by bisection.
/// @throws std::invalid_argument unless 0 < p < 1 and df1, df2 are positive and finite.
double f_quantile(double p, double df1, double df2);

}  // namespace cdpr::doe
