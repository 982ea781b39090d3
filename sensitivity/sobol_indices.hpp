#pragma once
// Variance-based sensitivity: first-order and total Sobol' indices from the Saltelli design
// (Saltelli et al. 2010: S_i from f_B (f_ABi - f_A); Jansen 1999: ST_i from
// (f_A - f_ABi)^2 / 2), with percentile bootstrap intervals and their convergence with N.

#include <cstdint>
#include <string>
#include <vector>

#include <Eigen/Core>

namespace cdpr::sensitivity {

/// The Saltelli design in the unit cube: matrices A and B (n x d) from the first n points
/// after the origin of the 2d-dimensional Sobol' sequence, and AB_i (A with column i of B).
/// points() stacks them: A, B, AB_1, ..., AB_d, n(d + 2) rows.
struct SaltelliDesign {
  std::size_t n = 0;
  int dimension = 0;
  Eigen::MatrixXd a, b;
  Eigen::MatrixXd points() const;
  std::size_t size() const { return n * static_cast<std::size_t>(dimension + 2); }
};

/// @throws std::invalid_argument for n < 2, d < 1 or 2d beyond the Sobol' table.
SaltelliDesign saltelli_design(std::size_t n, int dimension);

struct SobolIndex {
  double S = 0.0, S_low = 0.0, S_high = 0.0;     ///< first order and its interval
  double ST = 0.0, ST_low = 0.0, ST_high = 0.0;  ///< total order and its interval
};

struct BootstrapSettings {
  std::size_t resamples = 1000;
  double level = 0.95;
  std::uint64_t seed = 1;
};

/// The indices at the first n rows of A and B (a prefix of the design).
struct SobolConvergence {
  std::size_t n = 0;
  std::vector<SobolIndex> indices;
};

struct SobolResult {
  std::vector<SobolIndex> indices;  ///< one per input
  double mean = 0.0, variance = 0.0;  ///< of f over A and B
  std::vector<SobolConvergence> convergence;  ///< n = 64, 128, ... up to the design's n
};

/// The indices from y = f(points()), in the same row order (centred on the mean over A and
/// B first, which leaves the indices unchanged and the estimates far less noisy when the
/// mean is large against the spread).
/// @throws std::invalid_argument when y has the wrong size or a non-finite value, or the
///         variance is zero (a constant response has no indices).
SobolResult sobol_indices(const SaltelliDesign& design, const Eigen::VectorXd& y, const BootstrapSettings& bootstrap = {});

}  // namespace cdpr::sensitivity
