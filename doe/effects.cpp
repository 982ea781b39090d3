#include "doe/effects.hpp"

#include <cmath>
#include <stdexcept>

#include <Eigen/QR>

#include "doe/detail/response_check.hpp"

namespace cdpr::doe {
namespace {

void check_response(const FractionalPlan& plan, const Eigen::VectorXd& response) {
  detail::require_response(plan.run_count(), response);
}

EffectTable labelled_table(const FractionalPlan& plan) {
  EffectTable table;
  for (const AliasChain& chain : plan.alias_chains()) {
    const EffectMask leader = chain.words.front().mask;
    table.effects.push_back({plan.effect_label(leader), leader, 0.0});
  }
  return table;
}

}  // namespace

Eigen::VectorXd EffectTable::values() const {
  Eigen::VectorXd v(static_cast<Eigen::Index>(effects.size()));
  for (std::size_t i = 0; i < effects.size(); ++i) v(static_cast<Eigen::Index>(i)) = effects[i].value;
  return v;
}

EffectTable yates_effects(const FractionalPlan& plan, const Eigen::VectorXd& response) {
  check_response(plan, response);
  const Eigen::Index n = response.size();
  const Eigen::Index half = n / 2;
  // Each pass replaces the column by pairwise sums (top half) and differences (bottom
  // half); after m = log2(n) passes entry j is the contrast of Yates column j.
  Eigen::VectorXd column = response;
  Eigen::VectorXd next(n);
  for (std::size_t pass = 0; pass < plan.base_factors().size(); ++pass) {
    for (Eigen::Index i = 0; i < half; ++i) {
      next(i) = column(2 * i) + column(2 * i + 1);
      next(half + i) = column(2 * i + 1) - column(2 * i);
    }
    column.swap(next);
  }
  EffectTable table = labelled_table(plan);
  table.grand_mean = column(0) / static_cast<double>(n);
  for (std::size_t j = 0; j < table.effects.size(); ++j) {
    const double contrast = column(static_cast<Eigen::Index>(j) + 1);
    table.effects[j].value =
        plan.alias_chains()[j].base_sign * contrast / static_cast<double>(half);
  }
  return table;
}

EffectTable least_squares_effects(const FractionalPlan& plan, const Eigen::VectorXd& response) {
  check_response(plan, response);
  EffectTable table = labelled_table(plan);
  const Eigen::MatrixXd coded = plan.plan().coded();
  const Eigen::Index n = coded.rows();
  Eigen::MatrixXd model = Eigen::MatrixXd::Ones(n, static_cast<Eigen::Index>(table.effects.size()) + 1);
  for (std::size_t j = 0; j < table.effects.size(); ++j) {
    for (Eigen::Index f = 0; f < coded.cols(); ++f) {
      if ((table.effects[j].mask >> f) & 1U) {
        model.col(static_cast<Eigen::Index>(j) + 1).array() *= coded.col(f).array();
      }
    }
  }
  const Eigen::VectorXd beta = model.colPivHouseholderQr().solve(response);
  table.grand_mean = beta(0);
  for (std::size_t j = 0; j < table.effects.size(); ++j) {
    table.effects[j].value = 2.0 * beta(static_cast<Eigen::Index>(j) + 1);
  }
  return table;
}

}  // namespace cdpr::doe
