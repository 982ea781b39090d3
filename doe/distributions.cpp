#include "doe/distributions.hpp"

#include <boost/math/distributions/fisher_f.hpp>
#include <boost/math/distributions/normal.hpp>
#include <boost/math/distributions/students_t.hpp>
#include <boost/math/special_functions/beta.hpp>

#include <cmath>
#include <sstream>
#include <stdexcept>
#include <string>

// Thin wrappers over Boost.Math: the argument checks name the function and the value, as
// every other input check of the project does; the numbers are Boost's.
namespace cdpr::doe {
namespace {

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

}  // namespace

double regularized_incomplete_beta(double x, double a, double b) {
  check_positive("regularized_incomplete_beta", "a", a);
  check_positive("regularized_incomplete_beta", "b", b);
  if (!(x >= 0.0 && x <= 1.0)) {
    throw std::invalid_argument("regularized_incomplete_beta: x = " + format(x) + " must lie in [0, 1]");
  }
  return boost::math::ibeta(a, b, x);
}

double normal_cdf(double z) { return boost::math::cdf(boost::math::normal_distribution<double>(), z); }

double normal_quantile(double p) {
  check_probability("normal_quantile", p);
  return boost::math::quantile(boost::math::normal_distribution<double>(), p);
}

double student_t_cdf(double t, double df) {
  check_positive("student_t_cdf", "df", df);
  return boost::math::cdf(boost::math::students_t_distribution<double>(df), t);
}

double student_t_quantile(double p, double df) {
  check_probability("student_t_quantile", p);
  check_positive("student_t_quantile", "df", df);
  return boost::math::quantile(boost::math::students_t_distribution<double>(df), p);
}

double f_cdf(double f, double df1, double df2) {
  check_positive("f_cdf", "df1", df1);
  check_positive("f_cdf", "df2", df2);
  if (!(f > 0.0)) return 0.0;
  return boost::math::cdf(boost::math::fisher_f_distribution<double>(df1, df2), f);
}

double f_survival(double f, double df1, double df2) {
  check_positive("f_survival", "df1", df1);
  check_positive("f_survival", "df2", df2);
  if (!(f > 0.0)) return 1.0;
  if (std::isinf(f)) return 0.0;
  return boost::math::cdf(boost::math::complement(boost::math::fisher_f_distribution<double>(df1, df2), f));
}

double f_quantile(double p, double df1, double df2) {
  check_probability("f_quantile", p);
  check_positive("f_quantile", "df1", df1);
  check_positive("f_quantile", "df2", df2);
  return boost::math::quantile(boost::math::fisher_f_distribution<double>(df1, df2), p);
}

}  // namespace cdpr::doe
