#pragma once
// Designs for a second-order model (response-surface designs), in coded units: a factor's
// low and high levels are -1 and +1, its centre 0. Central composite designs (factorial
// corners, axial points at +-alpha, centre points), Box-Behnken designs, three-level
// factorials and grids. Knows nothing about robots.

#include <Eigen/Core>
#include <string>
#include <utility>
#include <vector>


namespace cdpr::doe {

/// Where a central composite design's axial points stand.
enum class CompositeKind {
  kFaceCentred,    ///< alpha = 1: every run inside the factor box, three levels per factor
  kCircumscribed,  ///< alpha = (2^k)^(1/4) (rotatable) unless given: axial points outside the box
  kInscribed,      ///< the circumscribed design scaled into the box: corners at +-1/alpha, axial at +-1
};

/// The kind of each run of a response-surface design.
enum class RunKind { kFactorial, kAxial, kEdge, kCentre };

struct SurfaceDesign {
  std::string name;            ///< "central composite (face-centred, alpha = 1)", ...
  Eigen::MatrixXd coded;       ///< runs x factors
  std::vector<RunKind> kinds;  ///< of each run
  double alpha = 0.0;          ///< composite designs: the axial points' distance over the corners' (0 otherwise)
  int centre_points = 0;
  /// The largest |coded| level: where the design reaches beyond the factor box (alpha > 1).
  double reach() const { return coded.size() == 0 ? 0.0 : coded.cwiseAbs().maxCoeff(); }
};

/// Most factors of a response-surface design (a full second-order model of 8 factors has 45 terms).
inline constexpr int kMaxSurfaceFactors = 8;

/// A central composite design of k factors: the 2^k corners, 2k axial points and the centre
/// points. `alpha` <= 0 takes the kind's: 1 face-centred, (2^k)^(1/4) otherwise (rotatable).
/// @throws std::invalid_argument for k outside [2, kMaxSurfaceFactors], centre_points < 0, or a
///         face-centred design with another alpha than 1.
SurfaceDesign central_composite(int k, CompositeKind kind, int centre_points, double alpha = 0.0);

/// A Box-Behnken design of k = 3, 4 or 5 factors: every pair of factors at its four corners
/// (+-1, +-1) with the others at 0, and the centre points (12, 24 or 40 runs without them).
/// @throws std::invalid_argument for another k or centre_points < 0.
SurfaceDesign box_behnken(int k, int centre_points);

/// Every combination of `levels[f]` evenly spaced coded levels in [-1, 1] per factor (the
/// first factor fastest); three levels each is the three-level factorial 3^k.
/// @throws std::invalid_argument for no factor, fewer than 2 levels, more than
///         kMaxSurfaceFactors factors, or more than 100000 runs.
SurfaceDesign grid_design(const std::vector<int>& levels, int centre_points = 0);

/// "factorial", "axial", "edge", "centre".
std::string to_string(RunKind kind);

}  // namespace cdpr::doe
