#include "doe/factorial_anova.hpp"

#include <cmath>
#include <cstddef>
#include <limits>
#include <stdexcept>
#include <string>
#include <utility>

#include "doe/distributions.hpp"
#include "doe/effect_word.hpp"

namespace cdpr::doe {
namespace {

constexpr double kNan = std::numeric_limits<double>::quiet_NaN();

// Every level combination exactly once: the run count is the product of the level counts
// and no two runs share a combination.
void check_complete(const FactorialPlan& plan) {
  const std::size_t runs = plan.run_count();
  constexpr std::size_t kLargest = std::numeric_limits<std::size_t>::max();
  std::size_t cells = 1;
  bool overflow = false;
  for (const Factor& factor : plan.factors()) {
    if (factor.level_count() > kLargest / cells) {
      overflow = true;
      break;
    }
    cells *= factor.level_count();
  }
  if (overflow || cells != runs) {
    throw std::invalid_argument(
        "plan has " + std::to_string(runs) + " runs; a complete factorial of its factors has " +
        (overflow ? "more than " + std::to_string(kLargest) : std::to_string(cells)) +
        " (every level combination exactly once)");
  }
  std::vector<std::size_t> first_run(cells, runs);  // per combination: its run, or none
  for (std::size_t r = 0; r < runs; ++r) {
    std::size_t cell = 0;
    for (std::size_t f = plan.factor_count(); f-- > 0;) {
      cell = cell * plan.factors()[f].level_count() + plan.level_index(r, f);
    }
    if (first_run[cell] != runs) {
      throw std::invalid_argument("runs " + std::to_string(first_run[cell]) + " and " +
                                  std::to_string(r) +
                                  " have the same level combination; a complete factorial has "
                                  "every combination exactly once");
    }
    first_run[cell] = r;
  }
}

void check_responses(const FactorialPlan& plan, const Eigen::MatrixXd& responses) {
  if (static_cast<std::size_t>(responses.rows()) != plan.run_count()) {
    throw std::invalid_argument("response matrix has " + std::to_string(responses.rows()) +
                                " rows; the plan has " + std::to_string(plan.run_count()) +
                                " runs");
  }
  if (responses.cols() == 0) {
    throw std::invalid_argument("response matrix has no columns; at least 1 replicate is needed");
  }
  for (Eigen::Index c = 0; c < responses.cols(); ++c) {
    for (Eigen::Index r = 0; r < responses.rows(); ++r) {
      if (!std::isfinite(responses(r, c))) {
        throw std::invalid_argument("response of run " + std::to_string(r) + ", replicate " +
                                    std::to_string(c) + " = " +
                                    std::to_string(responses(r, c)) + " is not finite");
      }
    }
  }
}

// Mean of `values` over the runs in each group; group(r) in [0, groups).
template <typename Group>
Eigen::VectorXd group_means(const Eigen::VectorXd& values, Eigen::Index groups, Group group) {
  Eigen::VectorXd sum = Eigen::VectorXd::Zero(groups);
  Eigen::VectorXd count = Eigen::VectorXd::Zero(groups);
  for (Eigen::Index r = 0; r < values.size(); ++r) {
    sum(group(r)) += values(r);
    count(group(r)) += 1.0;
  }
  return sum.cwiseQuotient(count);
}

AnovaRow term_row(std::string source, double ss, int df) {
  return {std::move(source), ss, df, ss / df, kNan, kNan};
}

// The main effect of every factor: its level means about the grand mean (into
// level_effect), added to `fitted`; one row each.
void add_main_effects(const FactorialPlan& plan, const Eigen::VectorXd& centred, Eigen::Index replicates,
                      std::vector<Eigen::VectorXd>* level_effect, Eigen::VectorXd* fitted, FactorialAnova* table) {
  const Eigen::MatrixXi& levels = plan.level_indices();
  for (std::size_t i = 0; i < plan.factor_count(); ++i) {
    const auto f = static_cast<Eigen::Index>(i);
    const auto count = static_cast<Eigen::Index>(plan.factors()[i].level_count());
    Eigen::VectorXd& effect = (*level_effect)[i];
    effect = group_means(centred, count, [&](Eigen::Index r) { return levels(r, f); });
    double ss = 0.0;
    for (Eigen::Index r = 0; r < centred.size(); ++r) {
      (*fitted)(r) += effect(levels(r, f));
      ss += effect(levels(r, f)) * effect(levels(r, f));
    }
    ss *= static_cast<double>(replicates);
    table->terms.push_back(term_row(effect_label(EffectMask{1} << i, plan.factors()), ss, static_cast<int>(count) - 1));
  }
}

// The interaction of factors i and j: the cell means less both main effects, added to `fitted`.
void add_interaction(const FactorialPlan& plan, const Eigen::VectorXd& centred, Eigen::Index replicates, std::size_t i,
                     std::size_t j, const std::vector<Eigen::VectorXd>& level_effect, Eigen::VectorXd* fitted,
                     FactorialAnova* table) {
  const Eigen::MatrixXi& levels = plan.level_indices();
  const auto fi = static_cast<Eigen::Index>(i);
  const auto fj = static_cast<Eigen::Index>(j);
  const Eigen::Index li = level_effect[i].size();
  const Eigen::Index lj = level_effect[j].size();
  Eigen::VectorXd cell = group_means(centred, li * lj, [&](Eigen::Index r) { return levels(r, fi) + li * levels(r, fj); });
  for (Eigen::Index b = 0; b < lj; ++b) {
    for (Eigen::Index a = 0; a < li; ++a) {
      cell(a + li * b) -= level_effect[i](a) + level_effect[j](b);
    }
  }
  double ss = 0.0;
  for (Eigen::Index r = 0; r < centred.size(); ++r) {
    const double interaction = cell(levels(r, fi) + li * levels(r, fj));
    (*fitted)(r) += interaction;
    ss += interaction * interaction;
  }
  ss *= static_cast<double>(replicates);
  const EffectMask mask = (EffectMask{1} << i) | (EffectMask{1} << j);
  table->terms.push_back(term_row(effect_label(mask, plan.factors()), ss, static_cast<int>((li - 1) * (lj - 1))));
}

// The residual of the fitted model and every term's F test against it (none when the
// residual has no degree of freedom or is zero to rounding).
void add_residual_and_tests(const Eigen::MatrixXd& responses, double grand_mean, const Eigen::VectorXd& fitted,
                            FactorialAnova* table) {
  const double sst = (responses.array() - grand_mean).square().sum();
  const int total_df = static_cast<int>(responses.size()) - 1;
  table->total = {"total", sst, total_df, sst / total_df, kNan, kNan};
  const double ssr = ((responses.array() - grand_mean).colwise() - fitted.array()).square().sum();
  int residual_df = total_df;
  for (const AnovaRow& row : table->terms) residual_df -= row.degrees_of_freedom;
  table->residual = {"residual", ssr, residual_df, residual_df > 0 ? ssr / residual_df : kNan, kNan, kNan};

  const double largest = responses.cwiseAbs().maxCoeff();
  const auto observations = static_cast<double>(responses.size());
  if (residual_df == 0) {
    table->no_f_test_reason =
        "the residual has 0 degrees of freedom (an unreplicated plan of at most two "
        "factors): there is no error to test the terms against";
  } else if (std::sqrt(ssr / observations) <= kZeroResidualRelative * largest) {
    table->no_f_test_reason =
        "the residual mean square is zero (the model fits every response to rounding): "
        "F is undefined";
  } else {
    for (AnovaRow& row : table->terms) {
      row.f_value = row.mean_square / table->residual.mean_square;
      row.p_value = f_survival(row.f_value, row.degrees_of_freedom, residual_df);
    }
  }
}

}  // namespace

FactorialAnova factorial_anova(const FactorialPlan& plan, const Eigen::MatrixXd& responses) {
  check_complete(plan);
  check_responses(plan, responses);
  const std::size_t k = plan.factor_count();
  const double grand_mean = responses.mean();
  // Run means about the grand mean; every marginal mean below is balanced, so the mean
  // of run means is the mean of the observations.
  const Eigen::VectorXd centred = responses.rowwise().mean().array() - grand_mean;
  Eigen::VectorXd fitted = Eigen::VectorXd::Zero(responses.rows());  // model, about the grand mean

  FactorialAnova table;
  std::vector<Eigen::VectorXd> level_effect(k);  // per factor: level mean - grand mean
  add_main_effects(plan, centred, responses.cols(), &level_effect, &fitted, &table);
  for (std::size_t i = 0; i < k; ++i) {
    for (std::size_t j = i + 1; j < k; ++j) add_interaction(plan, centred, responses.cols(), i, j, level_effect, &fitted, &table);
  }
  add_residual_and_tests(responses, grand_mean, fitted, &table);
  return table;
}

}  // namespace cdpr::doe
