#include "doe/distributions.hpp"

#include <cmath>
#include <limits>
#include <sstream>
#include <stdexcept>
#include <string>

namespace cdpr::doe {
namespace {

constexpr int kMaxFractionTerms = 100000;
constexpr double kTiny = 1e-300;

std::string format(double v) {
  std::ostringstream out;
  out.precision(17);
  out << v;
  return out.str();
}

void check_positive(const char* function, const char* name, double v) {
  if (!(v > 0.0) || !std::isfinite(v)) {
    throw std::invalid_argument(std::string(function) + ": " + name + " = " + format(v) +
                                " must be positive and finite");
  }
}

void check_probability(const char* function, double p) {
  if (!(p > 0.0 && p < 1.0)) {
    throw std::invalid_argument(std::string(function) + ": probability p = " + format(p) +
                                " must lie in (0, 1)");
  }
}

// Continued fraction of I_x(a, b) (Numerical Recipes' betacf, modified Lentz).
double beta_fraction(double x, double a, double b) {
  const double qab = a + b;
  const double qap = a + 1.0;
  const double qam = a - 1.0;
  double c = 1.0;
  double d = 1.0 - qab * x / qap;
  if (std::fabs(d) < kTiny) d = kTiny;
  d = 1.0 / d;
  double h = d;
  for (int m = 1; m <= kMaxFractionTerms; ++m) {
    const double m2 = 2.0 * m;
    double aa = m * (b - m) * x / ((qam + m2) * (a + m2));
    d = 1.0 + aa * d;
    if (std::fabs(d) < kTiny) d = kTiny;
    c = 1.0 + aa / c;
    if (std::fabs(c) < kTiny) c = kTiny;
    d = 1.0 / d;
    h *= d * c;
    aa = -(a + m) * (qab + m) * x / ((a + m2) * (qap + m2));
    d = 1.0 + aa * d;
    if (std::fabs(d) < kTiny) d = kTiny;
    c = 1.0 + aa / c;
    if (std::fabs(c) < kTiny) c = kTiny;
    d = 1.0 / d;
    const double step = d * c;
    h *= step;
    if (std::fabs(step - 1.0) < 1e-16) break;
  }
  return h;
}

// The x >= 0 with upper_tail(x) = q, for a decreasing upper_tail with upper_tail(0) >= q:
// the bracket [0, hi] is doubled until it holds the root, then bisected until it no
// longer shrinks in double precision.
template <typename Tail>
double solve_upper_tail(Tail upper_tail, double q) {
  double lo = 0.0;
  double hi = 1.0;
  while (upper_tail(hi) > q && hi < std::numeric_limits<double>::max() / 4) hi *= 2.0;
  for (int i = 0; i < 2000; ++i) {
    const double mid = 0.5 * (lo + hi);
    if (mid <= lo || mid >= hi) break;
    (upper_tail(mid) > q ? lo : hi) = mid;
  }
  return 0.5 * (lo + hi);
}

// Upper tail P(T > t) for t >= 0.
double t_upper_tail(double t, double df) {
  return 0.5 * regularized_incomplete_beta(df / (df + t * t), 0.5 * df, 0.5);
}

}  // namespace

double regularized_incomplete_beta(double x, double a, double b) {
  check_positive("regularized_incomplete_beta", "a", a);
  check_positive("regularized_incomplete_beta", "b", b);
  if (!(x >= 0.0 && x <= 1.0)) {
    throw std::invalid_argument("regularized_incomplete_beta: x = " + format(x) +
                                " must lie in [0, 1]");
  }
  if (x == 0.0 || x == 1.0) return x;
  const double log_front = std::lgamma(a + b) - std::lgamma(a) - std::lgamma(b) +
                           a * std::log(x) + b * std::log1p(-x);
  const double front = std::exp(log_front);
  if (x < (a + 1.0) / (a + b + 2.0)) return front * beta_fraction(x, a, b) / a;
  return 1.0 - front * beta_fraction(1.0 - x, b, a) / b;
}

double normal_cdf(double z) { return 0.5 * std::erfc(-z / std::sqrt(2.0)); }

double normal_quantile(double p) {
  check_probability("normal_quantile", p);
  const double tail = p < 0.5 ? p : 1.0 - p;  // solve on the smaller tail
  const double z =
      solve_upper_tail([](double x) { return 0.5 * std::erfc(x / std::sqrt(2.0)); }, tail);
  return p < 0.5 ? -z : z;
}

double student_t_cdf(double t, double df) {
  check_positive("student_t_cdf", "df", df);
  if (std::isnan(t)) return t;
  const double upper = std::isinf(t) ? 0.0 : t_upper_tail(std::fabs(t), df);
  return t >= 0.0 ? 1.0 - upper : upper;
}

double student_t_quantile(double p, double df) {
  check_probability("student_t_quantile", p);
  check_positive("student_t_quantile", "df", df);
  const double tail = p < 0.5 ? p : 1.0 - p;  // solve on the smaller tail, by symmetry
  const double t = solve_upper_tail([df](double x) { return t_upper_tail(x, df); }, tail);
  return p < 0.5 ? -t : t;
}

double f_cdf(double f, double df1, double df2) {
  check_positive("f_cdf", "df1", df1);
  check_positive("f_cdf", "df2", df2);
  if (!(f > 0.0)) return 0.0;
  if (std::isinf(f)) return 1.0;
  return regularized_incomplete_beta(df1 * f / (df1 * f + df2), 0.5 * df1, 0.5 * df2);
}

double f_survival(double f, double df1, double df2) {
  check_positive("f_survival", "df1", df1);
  check_positive("f_survival", "df2", df2);
  if (!(f > 0.0)) return 1.0;
  if (std::isinf(f)) return 0.0;
  return regularized_incomplete_beta(df2 / (df2 + df1 * f), 0.5 * df2, 0.5 * df1);
}

double f_quantile(double p, double df1, double df2) {
  check_probability("f_quantile", p);
  check_positive("f_quantile", "df1", df1);
  check_positive("f_quantile", "df2", df2);
  return solve_upper_tail([df1, df2](double f) { return f_survival(f, df1, df2); }, 1.0 - p);
}

}  // namespace cdpr::doe
