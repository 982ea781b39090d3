#include "doe/plackett_burman.hpp"

#include "doe/detail/response_check.hpp"

#include <cmath>
#include <stdexcept>
#include <string>
#include <utility>

namespace cdpr::doe {
namespace {

// First rows of Plackett and Burman (1946), '+' and '-'.
constexpr const char* kFirstRow12 = "++-+++---+-";
constexpr const char* kFirstRow20 = "++--++++-+-+----++-";
constexpr const char* kFirstRow24 = "+++++-+-++--++--+-+----";

void require_two_levels(const Factor& factor) {
  if (factor.level_count() != 2) {
    throw std::invalid_argument("factor '" + factor.name() + "' has " +
                                std::to_string(factor.level_count()) +
                                " levels; a two-level plan needs exactly 2");
  }
}

}  // namespace

FactorialPlan plackett_burman(std::vector<Factor> factors) {
  const std::size_t k = factors.size();
  if (k == 0) {
    throw std::invalid_argument("a Plackett-Burman plan needs at least one factor, got 0");
  }
  if (k > kMaxPlackettBurmanFactors) {
    throw std::invalid_argument("Plackett-Burman plan has " + std::to_string(k) +
                                " factors; at most " +
                                std::to_string(kMaxPlackettBurmanFactors) +
                                " are supported (24 runs)");
  }
  for (const Factor& factor : factors) require_two_levels(factor);
  const std::string first_row = k < 12 ? kFirstRow12 : k < 20 ? kFirstRow20 : kFirstRow24;
  const std::size_t columns = first_row.size();  // N - 1
  const auto runs = static_cast<Eigen::Index>(columns + 1);
  Eigen::MatrixXi levels = Eigen::MatrixXi::Zero(runs, static_cast<Eigen::Index>(k));
  for (std::size_t r = 0; r < columns; ++r) {  // the last row stays all minus
    for (std::size_t j = 0; j < k; ++j) {
      const char sign = first_row[(j + columns - r) % columns];
      levels(static_cast<Eigen::Index>(r), static_cast<Eigen::Index>(j)) = sign == '+' ? 1 : 0;
    }
  }
  return FactorialPlan(std::move(factors), std::move(levels));  // checks repeated names
}

Eigen::VectorXd main_effects(const FactorialPlan& plan, const Eigen::VectorXd& response) {
  for (const Factor& factor : plan.factors()) require_two_levels(factor);
  detail::require_response(plan.run_count(), response);
  const Eigen::MatrixXi& levels = plan.level_indices();
  Eigen::VectorXd effects(levels.cols());
  for (Eigen::Index f = 0; f < levels.cols(); ++f) {
    double sum[2] = {0.0, 0.0};
    int count[2] = {0, 0};
    for (Eigen::Index r = 0; r < levels.rows(); ++r) {
      sum[levels(r, f)] += response(r);
      ++count[levels(r, f)];
    }
    for (int level = 0; level < 2; ++level) {
      if (count[level] == 0) {
        const std::string& name = plan.factors()[static_cast<std::size_t>(f)].name();
        throw std::invalid_argument("factor '" + name + "' never takes level index " +
                                    std::to_string(level) +
                                    "; its main effect is undefined");
      }
    }
    effects(f) = sum[1] / count[1] - sum[0] / count[0];
  }
  return effects;
}

}  // namespace cdpr::doe
