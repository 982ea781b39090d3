#pragma once
// Internal helpers shared by the sensitivity library: number formatting and input checks
// that throw std::invalid_argument naming the function, the value and the limit.

#include <cstddef>
#include <string>
#include <vector>

#include <Eigen/Core>

namespace cdpr::sensitivity::detail {

// Shortest text that reads back to the same double ("0.1", "2e+11", "nan").
std::string format(double value);

// Throws unless `values` is non-empty, finite and strictly increasing; `what` names the
// sequence in the message ("uncertainty_band: parameter").
void check_strictly_increasing(const std::string& what, const std::vector<double>& values);

// Throws unless a count `actual` of `actual_name` equals `expected` of `expected_name`.
void check_same_size(const std::string& function, const std::string& expected_name,
                     std::size_t expected, const std::string& actual_name, std::size_t actual);

// Throws unless the axes are strictly increasing and `values` is x.size() by y.size().
void check_map_shape(const std::string& function, const std::vector<double>& x,
                     const std::vector<double>& y, const Eigen::MatrixXd& values);

}  // namespace cdpr::sensitivity::detail
