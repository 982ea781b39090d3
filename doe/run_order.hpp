#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

#include <Eigen/Core>

namespace cdpr::doe {

/// The order in which the runs of a plan are carried out, kept apart from the plan's
/// standard order: position i of the run order executes standard run standard_index(i).
class RunOrder {
 public:
  /// Run order from an explicit permutation of 0 .. n-1 (entry i = standard index of the
  /// i-th run carried out).
  /// @throws std::invalid_argument if it is empty or not a permutation.
  explicit RunOrder(std::vector<std::size_t> standard_indices);

  /// Runs carried out in standard order. @throws std::invalid_argument if run_count is 0.
  static RunOrder standard(std::size_t run_count);
  /// Random run order, reproducible from `seed` on every platform: a Fisher-Yates
  /// shuffle driven by std::mt19937_64(seed) with unbiased rejection sampling.
  /// @throws std::invalid_argument if run_count is 0.
  static RunOrder randomised(std::size_t run_count, std::uint64_t seed);

  std::size_t size() const { return order_.size(); }
  /// Standard index of the run carried out at `position`.
  /// @throws std::invalid_argument if position >= size().
  std::size_t standard_index(std::size_t position) const;
  /// Position in the run order of standard run `standard_index`.
  /// @throws std::invalid_argument if standard_index >= size().
  std::size_t position(std::size_t standard_index) const;
  const std::vector<std::size_t>& standard_indices() const { return order_; }

  /// Responses given in run order, rearranged into standard order.
  /// @throws std::invalid_argument if the length differs from size().
  Eigen::VectorXd to_standard_order(const Eigen::VectorXd& in_run_order) const;
  /// Values given in standard order (e.g. a synthetic response), rearranged into run order.
  /// @throws std::invalid_argument if the length differs from size().
  Eigen::VectorXd to_run_order(const Eigen::VectorXd& in_standard_order) const;

 private:
  std::vector<std::size_t> order_;     // position -> standard index
  std::vector<std::size_t> position_;  // standard index -> position
};

}  // namespace cdpr::doe
