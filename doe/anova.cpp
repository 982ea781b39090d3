#include "doe/anova.hpp"

#include <cmath>
#include <limits>
#include <stdexcept>

#include "doe/distributions.hpp"
#include "doe/effects.hpp"

namespace cdpr::doe {

AnovaTable anova(const FractionalPlan& plan, const Eigen::MatrixXd& responses) {
  if (static_cast<std::size_t>(responses.rows()) != plan.run_count()) {
    throw std::invalid_argument("response matrix has " + std::to_string(responses.rows()) +
                                " rows; the plan has " + std::to_string(plan.run_count()) +
                                " runs");
  }
  if (responses.cols() < 2) {
    throw std::invalid_argument("ANOVA with pure error needs at least 2 replicates per run, got " +
                                std::to_string(responses.cols()));
  }
  if (!responses.allFinite()) {
    throw std::invalid_argument("response matrix holds a value that is not finite");
  }
  constexpr double kNan = std::numeric_limits<double>::quiet_NaN();
  const Eigen::VectorXd means = responses.rowwise().mean();
  const auto n = static_cast<int>(responses.rows());
  const auto r = static_cast<int>(responses.cols());
  const double observations = static_cast<double>(n) * r;

  AnovaTable table;
  const double sse = (responses.colwise() - means).squaredNorm();
  const int error_df = n * (r - 1);
  table.pure_error = {"pure error", sse, error_df, sse / error_df, kNan, kNan};
  const double sst = (responses.array() - responses.mean()).square().sum();
  table.total = {"total", sst, n * r - 1, sst / (n * r - 1), kNan, kNan};

  for (const EffectEstimate& e : yates_effects(plan, means).effects) {
    const double ss = observations * e.value * e.value / 4.0;
    const double f = ss / table.pure_error.mean_square;
    const double p = std::isnan(f) ? kNan : f_survival(f, 1.0, error_df);
    table.effects.push_back({e.label, ss, 1, ss, f, p});
  }
  return table;
}

}  // namespace cdpr::doe
