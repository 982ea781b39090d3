#include "doe/lenth.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>
#include <vector>

#include "doe/distributions.hpp"

namespace cdpr::doe {
namespace {

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  const std::size_t n = v.size();
  return n % 2 == 1 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

}  // namespace

LenthResult lenth_analysis(const Eigen::VectorXd& effects, double alpha) {
  if (effects.size() == 0) {
    throw std::invalid_argument("Lenth's method needs at least one effect, got 0");
  }
  if (!(alpha > 0.0 && alpha < 1.0)) {
    throw std::invalid_argument("Lenth's method: alpha = " + std::to_string(alpha) +
                                " must lie in (0, 1)");
  }
  std::vector<double> magnitudes;
  for (Eigen::Index i = 0; i < effects.size(); ++i) {
    if (!std::isfinite(effects(i))) {
      throw std::invalid_argument("Lenth's method: effect " + std::to_string(i) + " = " +
                                  std::to_string(effects(i)) + " is not finite");
    }
    magnitudes.push_back(std::fabs(effects(i)));
  }
  const double m = static_cast<double>(magnitudes.size());
  LenthResult result;
  result.s0 = 1.5 * median(magnitudes);
  std::vector<double> trimmed;
  for (const double c : magnitudes) {
    if (c < 2.5 * result.s0) trimmed.push_back(c);
  }
  result.pse = trimmed.empty() ? 0.0 : 1.5 * median(trimmed);
  result.degrees_of_freedom = m / 3.0;
  const double gamma = 0.5 * (1.0 + std::pow(1.0 - alpha, 1.0 / m));
  result.t_me = student_t_quantile(1.0 - 0.5 * alpha, result.degrees_of_freedom);
  result.t_sme = student_t_quantile(gamma, result.degrees_of_freedom);
  result.me = result.t_me * result.pse;
  result.sme = result.t_sme * result.pse;
  return result;
}

}  // namespace cdpr::doe
