#pragma once
// Rank-1 lattice rules: the N points frac(k z / N), k = 0..N-1, of the unit cube, equally
// weighted. On a periodic integrand (one mapped by a periodising transformation such as
// Sidi's) the squared worst-case error P below falls like N^-2, up to logarithms, for a
// well-chosen generating vector z, where a tensor-product rule's of the same N falls like
// N^(-2/d) (Sloan and Joe, "Lattice methods for multiple integration", 1994). The vector is
// found component by component (CBC: Sloan and Reztsov 2002) for a weighted Korobov space of
// smoothness 1, whose squared worst-case error is
//   P(N, z) = -1 + (1/N) sum_k prod_j (1 + gamma_j 2 pi^2 B2(frac(k z_j / N))),
// with B2(x) = x^2 - x + 1/6 the Bernoulli polynomial.

#include <cstdint>
#include <vector>

#include <Eigen/Core>

namespace cdpr::sensitivity {

struct RankOneLattice {
  std::int64_t points = 0;               ///< N
  std::vector<std::int64_t> generator;   ///< z, one component per dimension, coprime with N

  /// The k-th point, frac(k z / N), for k in [0, N).
  Eigen::VectorXd point(std::int64_t k) const;
};

/// The squared worst-case error P(M, z) of the lattice's M-point sub-lattice (M divides N: the
/// points whose k is a multiple of N/M, frac(j z / M)) for product weights `weights`.
/// @throws std::invalid_argument if M does not divide N or the weights' count is not z's.
double squared_worst_case_error(const RankOneLattice& lattice, const std::vector<double>& weights, std::int64_t points);

/// CBC search for a lattice of N points (even) whose even-k points are also a good lattice,
/// for product weights (one per dimension, > 0): the axes take their components in order of
/// decreasing weight, the heaviest z = 1; each next component minimises P(N, z) + P(N/2, z)
/// over the candidates c in [1, N/2] coprime with N. Up to kFullSearchCandidates of them every
/// one is tried; beyond, that many distinct ones spread by the golden-ratio sequence, so that
/// the search costs O(N) rather than O(N^2). Deterministic, whatever the thread count.
/// @throws std::invalid_argument for N odd, < 4 or > kMaxLatticePoints, no weight, or a
///         weight not > 0 (naming it).
RankOneLattice embedded_lattice(std::int64_t points, const std::vector<double>& weights);

/// The points k = 1 .. N-1 (k = 0 is the corner left out) in an order where each lies near the
/// one before, for a solver that starts each from the one before: the unit cube cut into m^d
/// cells (m = round(N^(1/d)), about one point a cell), taken in rows along the first axis that
/// turn back at each end, the rows of every layer turning back too (a boustrophedon), and the
/// points of a row along it. Exact: from the integer coordinates k z_j mod N.
std::vector<std::int64_t> boustrophedon_order(const RankOneLattice& lattice);

/// Candidates tried for each component: every one up to this many.
constexpr std::int64_t kFullSearchCandidates = 2048;
/// Largest N: k z_j stays far within 64 bits.
constexpr std::int64_t kMaxLatticePoints = std::int64_t{1} << 31;

}  // namespace cdpr::sensitivity
