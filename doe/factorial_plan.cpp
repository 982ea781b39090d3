#include "doe/factorial_plan.hpp"

#include <stdexcept>
#include <utility>

namespace cdpr::doe {
namespace {

void check_factors(const std::vector<Factor>& factors) {
  if (factors.empty()) {
    throw std::invalid_argument("a plan needs at least one factor, got 0");
  }
  for (std::size_t i = 0; i < factors.size(); ++i) {
    for (std::size_t j = 0; j < i; ++j) {
      if (factors[i].name() == factors[j].name()) {
        throw std::invalid_argument("factor name '" + factors[i].name() +
                                    "' is used twice; names must be unique");
      }
    }
  }
}

}  // namespace

FactorialPlan::FactorialPlan(std::vector<Factor> factors, Eigen::MatrixXi level_indices)
    : factors_(std::move(factors)), levels_(std::move(level_indices)) {
  check_factors(factors_);
  if (levels_.rows() == 0) throw std::invalid_argument("a plan needs at least one run, got 0");
  if (static_cast<std::size_t>(levels_.cols()) != factors_.size()) {
    throw std::invalid_argument("level index table has " + std::to_string(levels_.cols()) +
                                " columns; expected one per factor, " +
                                std::to_string(factors_.size()));
  }
  for (Eigen::Index f = 0; f < levels_.cols(); ++f) {
    const auto& factor = factors_[static_cast<std::size_t>(f)];
    for (Eigen::Index r = 0; r < levels_.rows(); ++r) {
      const int index = levels_(r, f);
      if (index < 0 || static_cast<std::size_t>(index) >= factor.level_count()) {
        throw std::invalid_argument("run " + std::to_string(r) + ": level index " +
                                    std::to_string(index) + " of factor '" + factor.name() +
                                    "' must lie in [0, " +
                                    std::to_string(factor.level_count() - 1) + "]");
      }
    }
  }
}

std::size_t FactorialPlan::factor_index(const std::string& name) const {
  for (std::size_t i = 0; i < factors_.size(); ++i) {
    if (factors_[i].name() == name) return i;
  }
  throw std::invalid_argument("plan has no factor named '" + name + "'");
}

std::size_t FactorialPlan::level_index(std::size_t run, std::size_t factor) const {
  if (run >= run_count()) {
    throw std::invalid_argument("run " + std::to_string(run) + " must be below the run count " +
                                std::to_string(run_count()));
  }
  if (factor >= factor_count()) {
    throw std::invalid_argument("factor " + std::to_string(factor) +
                                " must be below the factor count " +
                                std::to_string(factor_count()));
  }
  return static_cast<std::size_t>(levels_(static_cast<Eigen::Index>(run),
                                          static_cast<Eigen::Index>(factor)));
}

double FactorialPlan::value(std::size_t run, std::size_t factor) const {
  const std::size_t index = level_index(run, factor);  // checks run and factor
  return factors_[factor].value(index);
}

const std::string& FactorialPlan::label(std::size_t run, std::size_t factor) const {
  const std::size_t index = level_index(run, factor);
  return factors_[factor].label(index);
}

Eigen::MatrixXd FactorialPlan::coded() const {
  Eigen::MatrixXd x(levels_.rows(), levels_.cols());
  for (Eigen::Index f = 0; f < levels_.cols(); ++f) {
    const auto& factor = factors_[static_cast<std::size_t>(f)];
    for (Eigen::Index r = 0; r < levels_.rows(); ++r) {
      x(r, f) = factor.coded(static_cast<std::size_t>(levels_(r, f)));
    }
  }
  return x;
}

FactorialPlan full_factorial(std::vector<Factor> factors) {
  check_factors(factors);
  std::size_t runs = 1;
  for (const Factor& factor : factors) {
    if (factor.level_count() > kMaxRuns / runs) {
      throw std::invalid_argument("full factorial plan would exceed the limit of " +
                                  std::to_string(kMaxRuns) + " runs");
    }
    runs *= factor.level_count();
  }
  Eigen::MatrixXi levels(static_cast<Eigen::Index>(runs),
                         static_cast<Eigen::Index>(factors.size()));
  for (std::size_t r = 0; r < runs; ++r) {
    std::size_t rest = r;  // mixed-radix digits, first factor least significant
    for (std::size_t f = 0; f < factors.size(); ++f) {
      levels(static_cast<Eigen::Index>(r), static_cast<Eigen::Index>(f)) =
          static_cast<int>(rest % factors[f].level_count());
      rest /= factors[f].level_count();
    }
  }
  return FactorialPlan(std::move(factors), std::move(levels));
}

}  // namespace cdpr::doe
