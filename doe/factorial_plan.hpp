#pragma once

#include <cstddef>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "doe/factor.hpp"

namespace cdpr::doe {

/// Largest number of runs a generated plan may have (2^20).
inline constexpr std::size_t kMaxRuns = std::size_t{1} << 20;

/// A plan as a table: its factors and, for every run, the level index of every factor.
/// Rows are in standard order (the order the plan was built in), never in run order;
/// see RunOrder for the order in which runs are carried out.
class FactorialPlan {
 public:
  /// @param level_indices runs x factors, entry (r, f) the level index of factor f in run r.
  /// @throws std::invalid_argument if there are no factors or no runs, a factor name
  ///         repeats, the column count differs from the factor count, or an index is out
  ///         of its factor's range.
  FactorialPlan(std::vector<Factor> factors, Eigen::MatrixXi level_indices);

  const std::vector<Factor>& factors() const { return factors_; }
  std::size_t factor_count() const { return factors_.size(); }
  std::size_t run_count() const { return static_cast<std::size_t>(levels_.rows()); }
  /// runs x factors level indices, standard order.
  const Eigen::MatrixXi& level_indices() const { return levels_; }

  /// Index of the factor called `name`. @throws std::invalid_argument if there is none.
  std::size_t factor_index(const std::string& name) const;
  /// Level index of factor `factor` in run `run`. @throws std::invalid_argument if either
  /// is out of range (the same holds for value, label).
  std::size_t level_index(std::size_t run, std::size_t factor) const;
  /// Numeric level of factor `factor` in run `run`.
  /// @throws std::invalid_argument also if that factor is categorical.
  double value(std::size_t run, std::size_t factor) const;
  /// Level label of factor `factor` in run `run`.
  const std::string& label(std::size_t run, std::size_t factor) const;
  /// runs x factors matrix of coded levels (see Factor::coded): the ±1 design matrix of
  /// a two-level plan.
  Eigen::MatrixXd coded() const;

 private:
  std::vector<Factor> factors_;
  Eigen::MatrixXi levels_;
};

/// Full factorial plan over all level combinations, two-level (2^k) or mixed-level
/// (L1 x L2 x ... runs), in standard order: the first factor varies fastest, as in
/// Yates order. Example: factors with 3 and 2 levels give the runs (0,0) (1,0) (2,0)
/// (0,1) (1,1) (2,1).
/// @throws std::invalid_argument if there are no factors, a name repeats, or the plan
///         would exceed kMaxRuns runs.
FactorialPlan full_factorial(std::vector<Factor> factors);

}  // namespace cdpr::doe
