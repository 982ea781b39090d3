#include "sensitivity/morris.hpp"

#include <cmath>
#include <numeric>
#include <random>
#include <stdexcept>
#include <string>

#include "sensitivity/detail/checks.hpp"

namespace cdpr::sensitivity {

MorrisDesign morris_design(int dimension, int trajectories, int levels, std::uint64_t seed) {
  if (dimension < 1) throw std::invalid_argument("morris_design: dimension must be at least 1");
  if (trajectories < 2) {
    throw std::invalid_argument("morris_design: trajectories = " + std::to_string(trajectories) + " must be at least 2");
  }
  if (levels < 2 || levels % 2 != 0) {
    throw std::invalid_argument("morris_design: levels = " + std::to_string(levels) + " must be even and at least 2");
  }
  MorrisDesign design;
  design.dimension = dimension;
  design.trajectories = trajectories;
  design.levels = levels;
  design.delta = levels / (2.0 * (levels - 1));
  const int steps = dimension + 1;
  design.points.resize(static_cast<Eigen::Index>(trajectories) * steps, dimension);
  std::mt19937_64 engine(seed);
  const int base_levels = levels / 2;  // the base point's levels: 0 .. 1 - Delta
  std::vector<int> order(static_cast<std::size_t>(dimension));
  for (int t = 0; t < trajectories; ++t) {
    Eigen::RowVectorXd x(dimension);
    for (int i = 0; i < dimension; ++i) x[i] = static_cast<double>(engine() % static_cast<std::uint64_t>(base_levels)) / (levels - 1);
    std::iota(order.begin(), order.end(), 0);
    for (int i = dimension; i > 1; --i) std::swap(order[static_cast<std::size_t>(i - 1)], order[engine() % static_cast<std::uint64_t>(i)]);
    const Eigen::Index first = static_cast<Eigen::Index>(t) * steps;
    design.points.row(first) = x;
    for (int k = 0; k < dimension; ++k) {
      const int i = order[static_cast<std::size_t>(k)];
      // Up from the base's low half, down when a coin says so and the move stays inside.
      const int dir = (engine() & 1) && x[i] - design.delta >= -1e-12 ? -1 : (x[i] + design.delta <= 1.0 + 1e-12 ? +1 : -1);
      x[i] += dir * design.delta;
      design.points.row(first + k + 1) = x;
      design.moved.push_back(i);
      design.direction.push_back(dir);
    }
  }
  return design;
}

std::vector<MorrisIndex> morris_indices(const MorrisDesign& design, const Eigen::VectorXd& y) {
  detail::check_same_size("morris_indices", "design rows", static_cast<std::size_t>(design.points.rows()), "responses",
                          static_cast<std::size_t>(y.size()));
  if (!y.allFinite()) throw std::invalid_argument("morris_indices: a response is not finite");
  const auto d = static_cast<std::size_t>(design.dimension);
  std::vector<std::vector<double>> effects(d);
  const int steps = design.dimension + 1;
  for (int t = 0; t < design.trajectories; ++t) {
    for (int k = 0; k < design.dimension; ++k) {
      const Eigen::Index row = static_cast<Eigen::Index>(t) * steps + k;
      const std::size_t step = static_cast<std::size_t>(t) * d + static_cast<std::size_t>(k);
      const double ee = (y[row + 1] - y[row]) / (design.direction[step] * design.delta);
      effects[static_cast<std::size_t>(design.moved[step])].push_back(ee);
    }
  }
  std::vector<MorrisIndex> out(d);
  for (std::size_t i = 0; i < d; ++i) {
    const double r = static_cast<double>(effects[i].size());
    double sum = 0.0, abs_sum = 0.0;
    for (double e : effects[i]) sum += e, abs_sum += std::abs(e);
    const double mu = sum / r;
    double ss = 0.0;
    for (double e : effects[i]) ss += (e - mu) * (e - mu);
    out[i] = {mu, abs_sum / r, std::sqrt(ss / (r - 1.0))};
  }
  return out;
}

}  // namespace cdpr::sensitivity
