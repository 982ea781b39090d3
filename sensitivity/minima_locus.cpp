#include "sensitivity/minima_locus.hpp"

#include <cmath>

#include "sensitivity/detail/checks.hpp"

namespace cdpr::sensitivity {
namespace {

struct Vertex {
  double t = 0.0;
  double value = 0.0;
  bool ok = false;
};

// Vertex of the parabola through (t0, f0), (t1, f1), (t2, f2) with t0 < t1 < t2 and
// f1 <= f0, f1 <= f2; not ok when the three samples are flat (no curvature).
Vertex parabola_vertex(double t0, double f0, double t1, double f1, double t2, double f2) {
  const double a = t1 - t0;
  const double b = t1 - t2;
  const double p = a * (f1 - f2);
  const double q = b * (f1 - f0);
  const double denominator = p - q;
  if (!(denominator != 0.0)) return {};
  const double t = t1 - 0.5 * (a * p - b * q) / denominator;
  // Lagrange form of the parabola, evaluated at its vertex.
  const double value = f0 * (t - t1) * (t - t2) / ((t0 - t1) * (t0 - t2)) +
                       f1 * (t - t0) * (t - t2) / ((t1 - t0) * (t1 - t2)) +
                       f2 * (t - t0) * (t - t1) / ((t2 - t0) * (t2 - t1));
  return {t, value, std::isfinite(t) && std::isfinite(value)};
}

}  // namespace

MinimaLocus minima_locus(const Map2D& map, MinimizeOver over, Refinement refinement) {
  detail::check_map_shape("minima_locus", map.x, map.y, map.values);
  const bool along_y = over == MinimizeOver::kY;
  const std::vector<double>& fixed_axis = along_y ? map.x : map.y;
  const std::vector<double>& t = along_y ? map.y : map.x;
  const std::size_t n = t.size();
  auto at = [&](std::size_t line, std::size_t k) {
    const auto r = static_cast<Eigen::Index>(along_y ? line : k);
    const auto c = static_cast<Eigen::Index>(along_y ? k : line);
    return map.values(r, c);
  };

  MinimaLocus locus;
  locus.over = over;
  for (std::size_t line = 0; line < fixed_axis.size(); ++line) {
    std::size_t best = n;
    for (std::size_t k = 0; k < n; ++k) {
      const double v = at(line, k);
      if (std::isfinite(v) && (best == n || v < at(line, best))) best = k;
    }
    if (best == n) {
      locus.skipped.push_back(line);
      continue;
    }
    LocusPoint point;
    double argmin = t[best];
    point.value = at(line, best);
    point.on_boundary = best == 0 || best + 1 == n || !std::isfinite(at(line, best - 1)) ||
                        !std::isfinite(at(line, best + 1));
    if (refinement == Refinement::kParabola && !point.on_boundary) {
      const Vertex v = parabola_vertex(t[best - 1], at(line, best - 1), t[best], point.value,
                                       t[best + 1], at(line, best + 1));
      if (v.ok) {
        argmin = v.t;
        point.value = v.value;
        point.refined = true;
      }
    }
    point.x = along_y ? fixed_axis[line] : argmin;
    point.y = along_y ? argmin : fixed_axis[line];
    point.i = along_y ? line : best;
    point.j = along_y ? best : line;
    locus.points.push_back(point);
  }
  return locus;
}

std::vector<double> locus_x(const MinimaLocus& locus) {
  std::vector<double> x;
  x.reserve(locus.points.size());
  for (const LocusPoint& p : locus.points) x.push_back(p.x);
  return x;
}

std::vector<double> locus_y(const MinimaLocus& locus) {
  std::vector<double> y;
  y.reserve(locus.points.size());
  for (const LocusPoint& p : locus.points) y.push_back(p.y);
  return y;
}

}  // namespace cdpr::sensitivity
