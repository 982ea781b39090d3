#pragma once
// The check every analysis of a response vector starts with.

#include <Eigen/Core>
#include <cstddef>

namespace cdpr::doe::detail {

/// @throws std::invalid_argument when `response` does not hold one finite value per run.
void require_response(std::size_t run_count, const Eigen::VectorXd& response);

}  // namespace cdpr::doe::detail
