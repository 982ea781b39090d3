#include "sensitivity/unit_designs.hpp"

#include <cmath>
#include <limits>
#include <numeric>
#include <random>
#include <stdexcept>
#include <string>
#include <vector>

namespace cdpr::sensitivity {

namespace {

void check(const char* what, std::size_t n, int dimension) {
  if (n == 0) throw std::invalid_argument(std::string(what) + ": n must be at least 1");
  if (dimension < 1) throw std::invalid_argument(std::string(what) + ": dimension " + std::to_string(dimension) + " must be at least 1");
}

// A double in [0, 1) from the top 53 bits: the same on every platform, unlike
// std::uniform_real_distribution.
double unit(std::mt19937_64& engine) { return std::ldexp(static_cast<double>(engine() >> 11), -53); }

// An integer in [0, bound) without modulo bias (rejection).
std::size_t below(std::mt19937_64& engine, std::size_t bound) {
  const std::uint64_t limit = std::numeric_limits<std::uint64_t>::max() - std::numeric_limits<std::uint64_t>::max() % bound;
  for (;;) {
    const std::uint64_t x = engine();
    if (x < limit) return static_cast<std::size_t>(x % bound);
  }
}

}  // namespace

Eigen::MatrixXd monte_carlo_points(std::size_t n, int dimension, std::uint64_t seed) {
  check("monte_carlo_points", n, dimension);
  std::mt19937_64 engine(seed);
  Eigen::MatrixXd u(static_cast<Eigen::Index>(n), dimension);
  for (Eigen::Index i = 0; i < u.rows(); ++i) {
    for (int d = 0; d < dimension; ++d) u(i, d) = unit(engine);
  }
  return u;
}

Eigen::MatrixXd latin_hypercube_points(std::size_t n, int dimension, std::uint64_t seed) {
  check("latin_hypercube_points", n, dimension);
  std::mt19937_64 engine(seed);
  Eigen::MatrixXd u(static_cast<Eigen::Index>(n), dimension);
  std::vector<std::size_t> slice(n);
  for (int d = 0; d < dimension; ++d) {
    std::iota(slice.begin(), slice.end(), std::size_t{0});
    for (std::size_t i = n; i > 1; --i) std::swap(slice[i - 1], slice[below(engine, i)]);  // Fisher-Yates
    for (std::size_t i = 0; i < n; ++i) {
      u(static_cast<Eigen::Index>(i), d) = (static_cast<double>(slice[i]) + unit(engine)) / static_cast<double>(n);
    }
  }
  return u;
}

}  // namespace cdpr::sensitivity
