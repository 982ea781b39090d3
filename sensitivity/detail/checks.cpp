#include "sensitivity/detail/checks.hpp"

#include <array>
#include <charconv>
#include <cmath>
#include <stdexcept>

namespace cdpr::sensitivity::detail {

std::string format(double value) {
  if (std::isnan(value)) return "nan";
  if (std::isinf(value)) return value > 0.0 ? "inf" : "-inf";
  std::array<char, 64> buffer{};
  const auto result = std::to_chars(buffer.data(), buffer.data() + buffer.size(), value);
  return std::string(buffer.data(), result.ptr);
}

void check_strictly_increasing(const std::string& what, const std::vector<double>& values) {
  if (values.empty()) {
    throw std::invalid_argument(what + " has 0 values; at least 1 is required");
  }
  for (std::size_t i = 0; i < values.size(); ++i) {
    if (!std::isfinite(values[i])) {
      throw std::invalid_argument(what + " value " + std::to_string(i) + " = " +
                                  format(values[i]) + " must be finite");
    }
    if (i > 0 && !(values[i] > values[i - 1])) {
      throw std::invalid_argument(what + " value " + std::to_string(i) + " = " +
                                  format(values[i]) + " must exceed the previous value " +
                                  format(values[i - 1]) + "; values must be strictly increasing");
    }
  }
}

void check_same_size(const std::string& function, const std::string& expected_name,
                     std::size_t expected, const std::string& actual_name, std::size_t actual) {
  if (expected != actual) {
    throw std::invalid_argument(function + ": " + expected_name + " has " +
                                std::to_string(expected) + " values but " + actual_name +
                                " has " + std::to_string(actual) + "; sizes must match");
  }
}

void check_map_shape(const std::string& function, const std::vector<double>& x,
                     const std::vector<double>& y, const Eigen::MatrixXd& values) {
  check_strictly_increasing(function + ": map x", x);
  check_strictly_increasing(function + ": map y", y);
  if (static_cast<std::size_t>(values.rows()) != x.size() ||
      static_cast<std::size_t>(values.cols()) != y.size()) {
    throw std::invalid_argument(function + ": map values are " +
                                std::to_string(values.rows()) + " x " +
                                std::to_string(values.cols()) + " but the axes are " +
                                std::to_string(x.size()) + " x " + std::to_string(y.size()) +
                                "; sizes must match");
  }
}

}  // namespace cdpr::sensitivity::detail
