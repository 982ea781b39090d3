#include "doe/run_order.hpp"

#include <random>
#include <stdexcept>
#include <string>
#include <utility>

namespace cdpr::doe {
namespace {

void check_run_count(std::size_t run_count) {
  if (run_count == 0) throw std::invalid_argument("run order needs at least one run, got 0");
}

void check_length(Eigen::Index length, std::size_t expected) {
  if (static_cast<std::size_t>(length) != expected) {
    throw std::invalid_argument("response vector has " + std::to_string(length) +
                                " entries; the run order has " + std::to_string(expected) +
                                " runs");
  }
}

}  // namespace

RunOrder::RunOrder(std::vector<std::size_t> standard_indices)
    : order_(std::move(standard_indices)) {
  check_run_count(order_.size());
  const std::size_t n = order_.size();
  position_.assign(n, n);
  for (std::size_t i = 0; i < n; ++i) {
    if (order_[i] >= n || position_[order_[i]] != n) {
      throw std::invalid_argument("run order entry " + std::to_string(i) + " = " +
                                  std::to_string(order_[i]) +
                                  " breaks the permutation of 0.." + std::to_string(n - 1));
    }
    position_[order_[i]] = i;
  }
}

RunOrder RunOrder::standard(std::size_t run_count) {
  check_run_count(run_count);
  std::vector<std::size_t> order(run_count);
  for (std::size_t i = 0; i < run_count; ++i) order[i] = i;
  return RunOrder(std::move(order));
}

RunOrder RunOrder::randomised(std::size_t run_count, std::uint64_t seed) {
  check_run_count(run_count);
  std::vector<std::size_t> order(run_count);
  for (std::size_t i = 0; i < run_count; ++i) order[i] = i;
  std::mt19937_64 rng(seed);
  for (std::size_t i = run_count - 1; i > 0; --i) {
    // Uniform j in [0, i]: reject the 2^64 mod (i + 1) lowest draws, then reduce.
    const std::uint64_t range = static_cast<std::uint64_t>(i) + 1;
    const std::uint64_t threshold = (~range + 1) % range;
    std::uint64_t draw = rng();
    while (draw < threshold) draw = rng();
    std::swap(order[i], order[static_cast<std::size_t>(draw % range)]);
  }
  return RunOrder(std::move(order));
}

std::size_t RunOrder::standard_index(std::size_t position) const {
  if (position >= order_.size()) {
    throw std::invalid_argument("run position " + std::to_string(position) +
                                " must be below the run count " + std::to_string(order_.size()));
  }
  return order_[position];
}

std::size_t RunOrder::position(std::size_t standard_index) const {
  if (standard_index >= order_.size()) {
    throw std::invalid_argument("standard index " + std::to_string(standard_index) +
                                " must be below the run count " + std::to_string(order_.size()));
  }
  return position_[standard_index];
}

Eigen::VectorXd RunOrder::to_standard_order(const Eigen::VectorXd& in_run_order) const {
  check_length(in_run_order.size(), order_.size());
  Eigen::VectorXd out(in_run_order.size());
  for (std::size_t i = 0; i < order_.size(); ++i) {
    out(static_cast<Eigen::Index>(order_[i])) = in_run_order(static_cast<Eigen::Index>(i));
  }
  return out;
}

Eigen::VectorXd RunOrder::to_run_order(const Eigen::VectorXd& in_standard_order) const {
  check_length(in_standard_order.size(), order_.size());
  Eigen::VectorXd out(in_standard_order.size());
  for (std::size_t i = 0; i < order_.size(); ++i) {
    out(static_cast<Eigen::Index>(i)) = in_standard_order(static_cast<Eigen::Index>(order_[i]));
  }
  return out;
}

}  // namespace cdpr::doe
