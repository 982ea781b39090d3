#include "doe/detail/response_check.hpp"

#include <cmath>
#include <stdexcept>
#include <string>

namespace cdpr::doe::detail {

void require_response(std::size_t run_count, const Eigen::VectorXd& response) {
  if (static_cast<std::size_t>(response.size()) != run_count) {
    throw std::invalid_argument("response vector has " + std::to_string(response.size()) +
                                " entries; the plan has " + std::to_string(run_count) + " runs");
  }
  for (Eigen::Index i = 0; i < response.size(); ++i) {
    if (!std::isfinite(response(i))) {
      throw std::invalid_argument("response of run " + std::to_string(i) + " = " +
                                  std::to_string(response(i)) + " is not finite");
    }
  }
}

}  // namespace cdpr::doe::detail
