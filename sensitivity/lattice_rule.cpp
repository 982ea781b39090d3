#include "sensitivity/lattice_rule.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <stdexcept>
#include <string>

#include "sensitivity/sweep.hpp"

namespace cdpr::sensitivity {

namespace {

constexpr double kPi = 3.14159265358979323846;

// The Korobov kernel of smoothness 1: 2 pi^2 B2(x).
double kernel(double x) { return 2.0 * kPi * kPi * (x * x - x + 1.0 / 6.0); }

// One level of the embedded search: the M-point sub-lattice, its kernel at r / M, and the
// running product over the components chosen so far, one factor per point.
struct Level {
  std::int64_t m = 0;
  std::vector<double> kernel_at, product;

  explicit Level(std::int64_t size) : m(size), kernel_at(static_cast<std::size_t>(size)), product(kernel_at.size(), 1.0) {
    for (std::int64_t r = 0; r < m; ++r) kernel_at[static_cast<std::size_t>(r)] = kernel(static_cast<double>(r) / m);
  }

  // P(M, z) with component c of weight gamma added to the chosen ones.
  double with(std::int64_t c, double gamma) const {
    double sum = 0.0;
    std::int64_t r = 0;  // k c mod M
    for (std::size_t k = 0; k < product.size(); ++k, r = (r + c) % m) {
      sum += product[k] * (1.0 + gamma * kernel_at[static_cast<std::size_t>(r)]);
    }
    return sum / static_cast<double>(m) - 1.0;
  }

  void add(std::int64_t c, double gamma) {
    std::int64_t r = 0;
    for (std::size_t k = 0; k < product.size(); ++k, r = (r + c) % m) product[k] *= 1.0 + gamma * kernel_at[static_cast<std::size_t>(r)];
  }
};

// The components tried: every c in [1, N/2] coprime with N (c and N - c give the same rule),
// or, where there are more, kFullSearchCandidates distinct ones of them picked by the
// golden-ratio sequence, in increasing order.
std::vector<std::int64_t> candidates(std::int64_t n) {
  std::vector<std::int64_t> coprime;
  for (std::int64_t c = 1; c <= n / 2; ++c) {
    if (std::gcd(c, n) == 1) coprime.push_back(c);
  }
  if (static_cast<std::int64_t>(coprime.size()) <= kFullSearchCandidates) return coprime;
  const double golden = (std::sqrt(5.0) - 1.0) / 2.0;
  std::vector<bool> taken(coprime.size(), false);
  std::int64_t count = 0;
  for (std::int64_t i = 1; count < kFullSearchCandidates; ++i) {
    const double fraction = std::fmod(static_cast<double>(i) * golden, 1.0);
    const auto at = std::min(coprime.size() - 1, static_cast<std::size_t>(fraction * static_cast<double>(coprime.size())));
    if (!taken[at]) taken[at] = true, ++count;
  }
  std::vector<std::int64_t> out;
  for (std::size_t i = 0; i < coprime.size(); ++i) {
    if (taken[i]) out.push_back(coprime[i]);
  }
  return out;
}

// The candidate of least P(N, z) + P(N/2, z); ties go to the smaller c (deterministic).
std::int64_t best_component(const std::vector<Level>& levels, const std::vector<std::int64_t>& tried, double gamma) {
  std::vector<double> value(tried.size());
  tbb_parallel_for()(tried.size(), [&](std::size_t i) {
    double v = 0.0;
    for (const Level& level : levels) v += level.with(tried[i], gamma);
    value[i] = v;
  });
  return tried[static_cast<std::size_t>(std::min_element(value.begin(), value.end()) - value.begin())];
}

}  // namespace

Eigen::VectorXd RankOneLattice::point(std::int64_t k) const {
  Eigen::VectorXd u(static_cast<Eigen::Index>(generator.size()));
  for (std::size_t j = 0; j < generator.size(); ++j) {
    u[static_cast<Eigen::Index>(j)] = static_cast<double>((k * generator[j]) % points) / static_cast<double>(points);
  }
  return u;
}

std::vector<std::int64_t> boustrophedon_order(const RankOneLattice& lattice) {
  const std::size_t d = lattice.generator.size();
  const std::int64_t n = lattice.points;
  if (d == 0 || n < 2) return {};
  const auto m = std::max<std::int64_t>(1, std::llround(std::pow(static_cast<double>(n), 1.0 / static_cast<double>(d))));
  struct Keyed {
    std::int64_t row, along, k;  // the row of the serpentine, the position along it, the point
  };
  std::vector<Keyed> keyed;
  keyed.reserve(static_cast<std::size_t>(n - 1));
  for (std::int64_t k = 1; k < n; ++k) {
    std::int64_t row = 0;
    for (std::size_t j = d - 1; j >= 1; --j) {  // the slowest axis first
      std::int64_t cell = (k * lattice.generator[j]) % n * m / n;
      if (row % 2 != 0) cell = m - 1 - cell;  // every other layer, row, ... turns back
      row = row * m + cell;
    }
    const std::int64_t along = (k * lattice.generator[0]) % n;
    keyed.push_back({row, row % 2 == 0 ? along : -along, k});
  }
  std::sort(keyed.begin(), keyed.end(), [](const Keyed& a, const Keyed& b) {
    return a.row != b.row ? a.row < b.row : a.along != b.along ? a.along < b.along : a.k < b.k;
  });
  std::vector<std::int64_t> order;
  order.reserve(keyed.size());
  for (const Keyed& p : keyed) order.push_back(p.k);
  return order;
}

double squared_worst_case_error(const RankOneLattice& lattice, const std::vector<double>& weights, std::int64_t points) {
  if (points < 1 || lattice.points % points != 0) {
    throw std::invalid_argument("squared_worst_case_error: " + std::to_string(points) + " points do not divide the lattice's " +
                                std::to_string(lattice.points));
  }
  if (weights.empty() || weights.size() != lattice.generator.size()) {
    throw std::invalid_argument("squared_worst_case_error: " + std::to_string(weights.size()) + " weights for " +
                                std::to_string(lattice.generator.size()) + " dimensions");
  }
  Level level(points);
  for (std::size_t j = 0; j + 1 < weights.size(); ++j) level.add(lattice.generator[j] % points, weights[j]);
  return level.with(lattice.generator.back() % points, weights.back());
}

RankOneLattice embedded_lattice(std::int64_t points, const std::vector<double>& weights) {
  if (points < 4 || points % 2 != 0 || points > kMaxLatticePoints) {
    throw std::invalid_argument("embedded_lattice: N = " + std::to_string(points) + " must be even, from 4 to " +
                                std::to_string(kMaxLatticePoints));
  }
  if (weights.empty()) throw std::invalid_argument("embedded_lattice: no weights (one per dimension)");
  for (std::size_t j = 0; j < weights.size(); ++j) {
    if (!(weights[j] > 0.0)) {
      throw std::invalid_argument("embedded_lattice: weight " + std::to_string(j) + " = " + std::to_string(weights[j]) + " must be > 0");
    }
  }
  std::vector<std::size_t> order(weights.size());
  std::iota(order.begin(), order.end(), std::size_t{0});
  std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return weights[a] > weights[b]; });
  RankOneLattice lattice{points, std::vector<std::int64_t>(weights.size(), 1)};
  std::vector<Level> levels{Level(points), Level(points / 2)};
  const std::vector<std::int64_t> tried = candidates(points);
  for (std::size_t rank = 0; rank < order.size(); ++rank) {
    const double gamma = weights[order[rank]];
    const std::int64_t c = rank == 0 ? 1 : best_component(levels, tried, gamma);
    lattice.generator[order[rank]] = c;
    for (Level& level : levels) level.add(c, gamma);
  }
  return lattice;
}

}  // namespace cdpr::sensitivity
