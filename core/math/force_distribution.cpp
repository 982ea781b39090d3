#include "core/math/force_distribution.hpp"

#include <Eigen/Dense>
#include <cmath>
#include <limits>
#include <numeric>
#include <stdexcept>
#include <vector>

#include <fmt/format.h>

namespace cdpr::core {

namespace {

constexpr double kRelativeTolerance = 1e-9;  // bounds, relative to |upper| + 1
constexpr double kWrenchRelativeTolerance = 1e-11;  // A t = w, relative to ||w|| + 1
constexpr double kMaxActiveSets = 1e6;

void require_distribution_inputs(const Eigen::MatrixXd& A, const Eigen::VectorXd& w, double lower, double upper) {
  if (!std::isfinite(lower) || !std::isfinite(upper) || lower > upper) {
    throw std::invalid_argument(fmt::format("tension bounds [{}, {}] N: they must be finite with lower <= upper", lower, upper));
  }
  if (A.rows() != w.size() || A.cols() < A.rows()) {
    throw std::invalid_argument(fmt::format("a structure matrix of {} x {} for a wrench of {}: it needs one row per wrench "
                                            "component and at least as many cables as rows", A.rows(), A.cols(), w.size()));
  }
  if (!A.allFinite() || !w.allFinite()) throw std::invalid_argument("the structure matrix or the wrench is not finite");
}

double bound_tolerance(double upper) { return kRelativeTolerance * (std::abs(upper) + 1.0); }

// The result with its residual, kInfeasible when the wrench or the bounds are not met.
ForceDistribution checked(const Eigen::MatrixXd& A, const Eigen::VectorXd& w, const Eigen::VectorXd& t,
                          DistributionMethod method, double lower, double upper) {
  ForceDistribution out;
  out.tensions = t;
  out.residual = (A * t - w).norm();
  const double tol = bound_tolerance(upper);
  const bool within = t.allFinite() && t.minCoeff() >= lower - tol && t.maxCoeff() <= upper + tol;
  const bool holds = out.residual <= kWrenchRelativeTolerance * (w.norm() + 1.0);
  out.method = within && holds ? method : DistributionMethod::kInfeasible;
  return out;
}

ForceDistribution least_squares(const Eigen::MatrixXd& A, const Eigen::VectorXd& w) {
  ForceDistribution out;
  out.tensions = A.completeOrthogonalDecomposition().solve(w);
  out.residual = (A * out.tensions - w).norm();
  return out;
}

}  // namespace

ForceDistribution closed_form_distribution(const Eigen::MatrixXd& A, const Eigen::VectorXd& w, double lower,
                                           double upper) {
  require_distribution_inputs(A, w, lower, upper);
  const double tol = bound_tolerance(upper);
  std::vector<Eigen::Index> free(static_cast<std::size_t>(A.cols()));
  std::iota(free.begin(), free.end(), Eigen::Index{0});
  Eigen::VectorXd t = Eigen::VectorXd::Zero(A.cols());
  Eigen::VectorXd held = w;  // what the free cables must still hold
  for (;;) {
    const auto m = static_cast<Eigen::Index>(free.size());
    const Eigen::MatrixXd A_free = A(Eigen::all, free);
    const Eigen::VectorXd mid = Eigen::VectorXd::Constant(m, 0.5 * (lower + upper));
    const Eigen::VectorXd t_free = mid + A_free.completeOrthogonalDecomposition().solve(held - A_free * mid);
    Eigen::Index worst = -1;
    double worst_by = tol;
    for (Eigen::Index k = 0; k < m; ++k) {
      const double by = std::max(lower - t_free[k], t_free[k] - upper);
      if (by > worst_by) worst = k, worst_by = by;
    }
    if (worst < 0) {
      t(free) = t_free;
      return checked(A, w, t, DistributionMethod::kClosedForm, lower, upper);
    }
    if (m <= A.rows()) break;  // square: nothing left to redistribute
    const double bound = t_free[worst] < lower ? lower : upper;
    const Eigen::Index cable = free[static_cast<std::size_t>(worst)];
    t[cable] = bound;
    held -= A.col(cable) * bound;
    free.erase(free.begin() + worst);
  }
  return least_squares(A, w);
}

namespace {

// The bounds lower <= t0 + N lambda <= upper as G lambda <= h.
struct NullSpaceBounds {
  Eigen::MatrixXd G;
  Eigen::VectorXd h;
};

NullSpaceBounds null_space_bounds(const Eigen::VectorXd& t0, const Eigen::MatrixXd& N, double lower, double upper) {
  const Eigen::Index m = N.rows();
  NullSpaceBounds b{Eigen::MatrixXd(2 * m, N.cols()), Eigen::VectorXd(2 * m)};
  b.G << N, -N;
  b.h << Eigen::VectorXd::Constant(m, upper) - t0, t0 - Eigen::VectorXd::Constant(m, lower);
  return b;
}

double active_set_count(Eigen::Index constraints, Eigen::Index redundancy) {
  double total = 0.0, term = 1.0;
  for (Eigen::Index k = 0; k <= redundancy; ++k) {
    total += term;
    term *= static_cast<double>(constraints - k) / static_cast<double>(k + 1);
  }
  return total;
}

// The next k-subset of {0, ..., n-1} in lexicographic order; false after the last.
bool next_subset(std::vector<Eigen::Index>* subset, Eigen::Index n) {
  std::vector<Eigen::Index>& s = *subset;
  const auto k = static_cast<Eigen::Index>(s.size());
  Eigen::Index i = k - 1;
  while (i >= 0 && s[static_cast<std::size_t>(i)] == n - k + i) --i;
  if (i < 0) return false;
  ++s[static_cast<std::size_t>(i)];
  for (Eigen::Index j = i + 1; j < k; ++j) s[static_cast<std::size_t>(j)] = s[static_cast<std::size_t>(j - 1)] + 1;
  return true;
}

// The minimum-norm point of the active rows `subset` of G lambda = h into *lambda, false when
// they are dependent. Up to three rows (every redundancy up to 3) through their Gram matrix
// G_s G_s^T on the stack, the enumeration's inner step; more by a complete orthogonal
// decomposition.
bool active_point(const NullSpaceBounds& b, const std::vector<Eigen::Index>& subset, Eigen::VectorXd* lambda) {
  const auto k = static_cast<Eigen::Index>(subset.size());
  lambda->setZero();
  if (k == 0) return true;
  if (k > 3) {
    const Eigen::CompleteOrthogonalDecomposition<Eigen::MatrixXd> cod(b.G(subset, Eigen::all));
    if (cod.rank() < k) return false;
    *lambda = cod.solve(b.h(subset));
    return true;
  }
  using Small = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, 0, 3, 3>;
  using SmallVector = Eigen::Matrix<double, Eigen::Dynamic, 1, 0, 3, 1>;
  Small gram(k, k);
  SmallVector h(k);
  for (Eigen::Index i = 0; i < k; ++i) {
    h(i) = b.h(subset[static_cast<std::size_t>(i)]);
    for (Eigen::Index j = 0; j < k; ++j) gram(i, j) = b.G.row(subset[static_cast<std::size_t>(i)]).dot(b.G.row(subset[static_cast<std::size_t>(j)]));
  }
  const Eigen::FullPivLU<Small> lu(gram);
  if (lu.rank() < k) return false;
  const SmallVector y = lu.solve(h);
  for (Eigen::Index i = 0; i < k; ++i) *lambda += y(i) * b.G.row(subset[static_cast<std::size_t>(i)]).transpose();
  return true;
}

// max_i (G lambda - h)_i, without a temporary.
double largest_violation(const NullSpaceBounds& b, const Eigen::VectorXd& lambda) {
  double worst = -std::numeric_limits<double>::infinity();
  for (Eigen::Index i = 0; i < b.G.rows(); ++i) worst = std::max(worst, b.G.row(i).dot(lambda) - b.h(i));
  return worst;
}

// The smallest lambda in {G lambda <= h} over every active set of at most r independent rows.
bool smallest_feasible(const NullSpaceBounds& b, double tol, Eigen::VectorXd* best) {
  const Eigen::Index r = b.G.cols(), rows = b.G.rows();
  bool found = false;
  double best_norm = 0.0;
  Eigen::VectorXd lambda(r);
  for (Eigen::Index k = 0; k <= r; ++k) {
    std::vector<Eigen::Index> subset(static_cast<std::size_t>(k));
    std::iota(subset.begin(), subset.end(), Eigen::Index{0});
    do {
      if (!active_point(b, subset, &lambda)) continue;
      if (largest_violation(b, lambda) > tol) continue;
      const double norm = lambda.norm();
      if (!found || norm < best_norm) *best = lambda, best_norm = norm, found = true;
    } while (next_subset(&subset, rows));
  }
  return found;
}

}  // namespace

ForceDistribution minimum_norm_distribution(const Eigen::MatrixXd& A, const Eigen::VectorXd& w, double lower,
                                            double upper) {
  require_distribution_inputs(A, w, lower, upper);
  const Eigen::JacobiSVD<Eigen::MatrixXd> svd(A, Eigen::ComputeThinU | Eigen::ComputeFullV);
  const Eigen::Index redundancy = A.cols() - svd.rank();
  if (active_set_count(2 * A.cols(), redundancy) > kMaxActiveSets) {
    throw std::invalid_argument(fmt::format("the minimum-norm tension distribution of {} cables with redundancy {} would "
                                            "enumerate more than {} active sets", A.cols(), redundancy, kMaxActiveSets));
  }
  // t = t0 + N lambda with t0 the minimum-norm solution, orthogonal to the null space N:
  // ||t||^2 = ||t0||^2 + ||lambda||^2, so the smallest feasible lambda is the answer.
  const Eigen::VectorXd t0 = svd.solve(w);
  const Eigen::MatrixXd N = svd.matrixV().rightCols(redundancy);
  Eigen::VectorXd lambda;
  if (!smallest_feasible(null_space_bounds(t0, N, lower, upper), bound_tolerance(upper), &lambda)) {
    return least_squares(A, w);
  }
  return checked(A, w, t0 + N * lambda, DistributionMethod::kMinimumNorm, lower, upper);
}

ForceDistribution distribute_forces(const Eigen::MatrixXd& A, const Eigen::VectorXd& w, double lower, double upper) {
  ForceDistribution closed = closed_form_distribution(A, w, lower, upper);
  if (closed.feasible()) return closed;
  return minimum_norm_distribution(A, w, lower, upper);
}

}  // namespace cdpr::core
