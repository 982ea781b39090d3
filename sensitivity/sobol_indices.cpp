#include "sensitivity/sobol_indices.hpp"

#include <algorithm>
#include <cmath>
#include <random>
#include <stdexcept>

#include "sensitivity/detail/checks.hpp"
#include "sensitivity/sobol_points.hpp"

namespace cdpr::sensitivity {

Eigen::MatrixXd SaltelliDesign::points() const {
  const auto rows = static_cast<Eigen::Index>(n);
  Eigen::MatrixXd out(static_cast<Eigen::Index>(size()), dimension);
  out.topRows(rows) = a;
  out.middleRows(rows, rows) = b;
  for (int i = 0; i < dimension; ++i) {
    Eigen::MatrixXd ab = a;
    ab.col(i) = b.col(i);
    out.middleRows((2 + i) * rows, rows) = ab;
  }
  return out;
}

SaltelliDesign saltelli_design(std::size_t n, int dimension) {
  if (n < 2) throw std::invalid_argument("saltelli_design: n = " + std::to_string(n) + " must be at least 2");
  if (dimension < 1) throw std::invalid_argument("saltelli_design: dimension must be at least 1");
  const Eigen::MatrixXd u = sobol_points(n + 1, 2 * dimension);  // throws beyond the table
  SaltelliDesign design;
  design.n = n;
  design.dimension = dimension;
  design.a = u.block(1, 0, static_cast<Eigen::Index>(n), dimension);
  design.b = u.block(1, dimension, static_cast<Eigen::Index>(n), dimension);
  return design;
}

namespace {

// The responses of one design split by matrix, for the rows `rows` (a bootstrap resample or
// a prefix).
class SplitResponses {
 public:
  SplitResponses(const SaltelliDesign& design, const Eigen::VectorXd& y) : n_(design.n), d_(design.dimension), y_(y) {}

  double a(std::size_t j) const { return y_[static_cast<Eigen::Index>(j)]; }
  double b(std::size_t j) const { return y_[static_cast<Eigen::Index>(n_ + j)]; }
  double ab(int i, std::size_t j) const { return y_[static_cast<Eigen::Index>((2 + static_cast<std::size_t>(i)) * n_ + j)]; }
  int dimension() const { return d_; }

 private:
  std::size_t n_;
  int d_;
  const Eigen::VectorXd& y_;
};

// Point estimates over the rows listed.
std::vector<std::pair<double, double>> estimate(const SplitResponses& f, const std::vector<std::size_t>& rows,
                                                double* variance) {
  double sum = 0.0, sum2 = 0.0;
  for (std::size_t j : rows) {
    sum += f.a(j) + f.b(j);
    sum2 += f.a(j) * f.a(j) + f.b(j) * f.b(j);
  }
  const double m = 2.0 * static_cast<double>(rows.size());
  const double mean = sum / m;
  const double v = sum2 / m - mean * mean;
  if (variance) *variance = v;
  std::vector<std::pair<double, double>> out;
  for (int i = 0; i < f.dimension(); ++i) {
    double first = 0.0, total = 0.0;
    for (std::size_t j : rows) {
      first += f.b(j) * (f.ab(i, j) - f.a(j));
      const double diff = f.a(j) - f.ab(i, j);
      total += 0.5 * diff * diff;
    }
    out.push_back({first / static_cast<double>(rows.size()) / v, total / static_cast<double>(rows.size()) / v});
  }
  return out;
}

double percentile(std::vector<double> values, double p) {
  std::sort(values.begin(), values.end());
  const double position = p * static_cast<double>(values.size() - 1);
  const auto lo = static_cast<std::size_t>(std::floor(position));
  const std::size_t hi = std::min(lo + 1, values.size() - 1);
  return values[lo] + (position - static_cast<double>(lo)) * (values[hi] - values[lo]);
}

std::vector<SobolIndex> with_intervals(const SplitResponses& f, std::size_t n, const BootstrapSettings& settings) {
  std::vector<std::size_t> rows(n);
  for (std::size_t j = 0; j < n; ++j) rows[j] = j;
  const auto point = estimate(f, rows, nullptr);
  const auto d = static_cast<std::size_t>(f.dimension());
  std::vector<std::vector<double>> first(d), total(d);
  std::mt19937_64 engine(settings.seed);
  for (std::size_t r = 0; r < settings.resamples; ++r) {
    for (std::size_t& j : rows) j = static_cast<std::size_t>(engine() % n);  // bias below 2^-40 for any n here
    const auto e = estimate(f, rows, nullptr);
    for (std::size_t i = 0; i < d; ++i) {
      first[i].push_back(e[i].first);
      total[i].push_back(e[i].second);
    }
  }
  const double tail = 0.5 * (1.0 - settings.level);
  std::vector<SobolIndex> out(d);
  for (std::size_t i = 0; i < d; ++i) {
    out[i] = {point[i].first, percentile(first[i], tail), percentile(first[i], 1.0 - tail),
              point[i].second, percentile(total[i], tail), percentile(total[i], 1.0 - tail)};
  }
  return out;
}

}  // namespace

SobolResult sobol_indices(const SaltelliDesign& design, const Eigen::VectorXd& y, const BootstrapSettings& bootstrap) {
  detail::check_same_size("sobol_indices", "design rows", design.size(), "responses", static_cast<std::size_t>(y.size()));
  if (!y.allFinite()) throw std::invalid_argument("sobol_indices: a response is not finite");
  if (bootstrap.resamples < 10) throw std::invalid_argument("sobol_indices: at least 10 bootstrap resamples");
  if (!(bootstrap.level > 0.0 && bootstrap.level < 1.0)) throw std::invalid_argument("sobol_indices: level must be in (0, 1)");
  // Centred on the mean over A and B (as SALib does): the first-order estimator multiplies
  // f_B by a difference, so an offset of f adds variance without changing the indices.
  const double centre = y.head(static_cast<Eigen::Index>(2 * design.n)).mean();
  const Eigen::VectorXd centred = y.array() - centre;
  const SplitResponses f(design, centred);
  std::vector<std::size_t> all(design.n);
  for (std::size_t j = 0; j < design.n; ++j) all[j] = j;
  SobolResult result;
  estimate(f, all, &result.variance);
  if (!(result.variance > 0.0)) throw std::invalid_argument("sobol_indices: the response has zero variance");
  result.mean = centre;
  result.indices = with_intervals(f, design.n, bootstrap);
  for (std::size_t n = 64; n < design.n; n *= 2) result.convergence.push_back({n, with_intervals(f, n, bootstrap)});
  result.convergence.push_back({design.n, result.indices});
  return result;
}

}  // namespace cdpr::sensitivity
