#include "sensitivity/sobol_points.hpp"

#include <boost/random/sobol.hpp>

#include <cmath>
#include <cstdint>
#include <stdexcept>
#include <string>

namespace cdpr::sensitivity {

Eigen::MatrixXd sobol_points(std::size_t n, int dimension) {
  using Engine = boost::random::sobol_engine<std::uint32_t, 32>;
  constexpr unsigned kMaxDimension = boost::random::default_sobol_table::max_dimension;
  if (n == 0) throw std::invalid_argument("sobol_points: n must be at least 1");
  if (dimension < 1 || static_cast<std::size_t>(dimension) > kMaxDimension) {
    throw std::invalid_argument("sobol_points: dimension " + std::to_string(dimension) + " is not within 1.." +
                                std::to_string(kMaxDimension));
  }
  Engine engine(static_cast<std::size_t>(dimension));
  // Boost's engine starts after the origin; with it, the first 2^m points are a (t, m, d)-net.
  Eigen::MatrixXd points = Eigen::MatrixXd::Zero(static_cast<Eigen::Index>(n), dimension);
  for (Eigen::Index i = 1; i < points.rows(); ++i) {
    for (int d = 0; d < dimension; ++d) points(i, d) = std::ldexp(static_cast<double>(engine()), -32);
  }
  return points;
}

}  // namespace cdpr::sensitivity
