#include "doe/response_surface_design.hpp"

#include <cmath>
#include <cstdio>
#include <stdexcept>
#include <string>

namespace cdpr::doe {

namespace {

void require_factors(int k, int low, int high, const std::string& design) {
  if (k < low || k > high) {
    throw std::invalid_argument(design + ": " + std::to_string(k) + " factors; it takes " + std::to_string(low) + " to " +
                                std::to_string(high));
  }
}

void require_centre_points(int centre_points) {
  if (centre_points < 0) throw std::invalid_argument("centre points: " + std::to_string(centre_points) + " must be >= 0");
}

// Appends a run.
void add(SurfaceDesign* d, const Eigen::RowVectorXd& run, RunKind kind) {
  d->coded.conservativeResize(d->coded.rows() + 1, run.size());
  d->coded.row(d->coded.rows() - 1) = run;
  d->kinds.push_back(kind);
}

void add_centre_points(SurfaceDesign* d, int k, int centre_points) {
  d->centre_points = centre_points;
  for (int i = 0; i < centre_points; ++i) add(d, Eigen::RowVectorXd::Zero(k), RunKind::kCentre);
}

std::string number(double x) {
  char text[32];
  std::snprintf(text, sizeof text, "%.6g", x);
  return text;
}

}  // namespace

SurfaceDesign central_composite(int k, CompositeKind kind, int centre_points, double alpha) {
  require_factors(k, 2, kMaxSurfaceFactors, "a central composite design");
  require_centre_points(centre_points);
  const double rotatable = std::pow(std::pow(2.0, k), 0.25);
  if (kind == CompositeKind::kFaceCentred && alpha > 0.0 && alpha != 1.0) {
    throw std::invalid_argument("a face-centred central composite design has alpha = 1, not " + number(alpha));
  }
  if (!(alpha > 0.0)) alpha = kind == CompositeKind::kFaceCentred ? 1.0 : rotatable;
  if (!(alpha >= 1.0) || !std::isfinite(alpha)) {
    throw std::invalid_argument("a central composite design's alpha = " + number(alpha) + " must be finite and >= 1");
  }
  const double corner = kind == CompositeKind::kInscribed ? 1.0 / alpha : 1.0;
  const double axial = kind == CompositeKind::kInscribed ? 1.0 : alpha;
  SurfaceDesign d;
  d.alpha = axial / corner;
  const char* names[] = {"face-centred", "circumscribed", "inscribed"};
  d.name = std::string("central composite (") + names[static_cast<int>(kind)] + ", alpha = " + number(d.alpha) + ")";
  for (int run = 0; run < (1 << k); ++run) {
    Eigen::RowVectorXd x(k);
    for (int f = 0; f < k; ++f) x[f] = (run >> f & 1) ? corner : -corner;  // the first factor fastest
    add(&d, x, RunKind::kFactorial);
  }
  for (int f = 0; f < k; ++f) {
    for (const double sign : {-1.0, 1.0}) {
      Eigen::RowVectorXd x = Eigen::RowVectorXd::Zero(k);
      x[f] = sign * axial;
      add(&d, x, RunKind::kAxial);
    }
  }
  add_centre_points(&d, k, centre_points);
  return d;
}

SurfaceDesign box_behnken(int k, int centre_points) {
  require_factors(k, 3, 5, "a Box-Behnken design");
  require_centre_points(centre_points);
  SurfaceDesign d;
  d.name = "Box-Behnken";
  for (int a = 0; a < k; ++a) {
    for (int b = a + 1; b < k; ++b) {
      for (int corner = 0; corner < 4; ++corner) {
        Eigen::RowVectorXd x = Eigen::RowVectorXd::Zero(k);
        x[a] = (corner & 1) ? 1.0 : -1.0;
        x[b] = (corner & 2) ? 1.0 : -1.0;
        add(&d, x, RunKind::kEdge);
      }
    }
  }
  add_centre_points(&d, k, centre_points);
  return d;
}

SurfaceDesign grid_design(const std::vector<int>& levels, int centre_points) {
  const int k = static_cast<int>(levels.size());
  require_factors(k, 1, kMaxSurfaceFactors, "a grid design");
  require_centre_points(centre_points);
  double runs = 1.0;
  for (const int n : levels) {
    if (n < 2) throw std::invalid_argument("a grid design needs at least 2 levels per factor, not " + std::to_string(n));
    runs *= n;
  }
  if (runs > 100000) throw std::invalid_argument("a grid design of " + number(runs) + " runs: at most 100000");
  SurfaceDesign d;
  bool three_level = true;
  for (const int n : levels) three_level = three_level && n == 3;
  d.name = three_level ? "three-level factorial" : "grid";
  for (int run = 0; run < static_cast<int>(runs); ++run) {
    Eigen::RowVectorXd x(k);
    int rest = run;
    for (int f = 0; f < k; ++f) {
      const int n = levels[static_cast<std::size_t>(f)];
      x[f] = -1.0 + 2.0 * (rest % n) / (n - 1);
      rest /= n;
    }
    add(&d, x, RunKind::kFactorial);
  }
  add_centre_points(&d, k, centre_points);
  return d;
}

std::string to_string(RunKind kind) {
  switch (kind) {
    case RunKind::kFactorial: return "factorial";
    case RunKind::kAxial: return "axial";
    case RunKind::kEdge: return "edge";
    case RunKind::kCentre: return "centre";
  }
  return "";
}

}  // namespace cdpr::doe
