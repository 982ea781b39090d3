#include "sensitivity/constrained_optimum.hpp"

#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>
#include <vector>

#include "sensitivity/detail/checks.hpp"
#include "sensitivity/detail/minimisation_key.hpp"

namespace cdpr::sensitivity {
namespace {

constexpr int kMaxBisections = 200;

// Coordinate of the neighbour of node k along an axis (step -1 or +1), one spacing
// beyond the grid's edge; false if the axis has a single node.
bool neighbour(const std::vector<double>& axis, std::size_t k, int step, double& out) {
  const std::size_t n = axis.size();
  if (n < 2) return false;
  if (step < 0) {
    out = k > 0 ? axis[k - 1] : 2.0 * axis[0] - axis[1];
  } else {
    out = k + 1 < n ? axis[k + 1] : 2.0 * axis[n - 1] - axis[n - 2];
  }
  return true;
}


}  // namespace

GridOptimum constrained_optimum(const Map2D& map, const CellPredicate& field) {
  detail::check_map_shape("constrained_optimum", map.x, map.y, map.values);
  auto feasible = [&field](double x, double y) { return !field || field(x, y); };
  GridOptimum best;
  for (std::size_t j = 0; j < map.y.size(); ++j) {
    for (std::size_t i = 0; i < map.x.size(); ++i) {
      if (!feasible(map.x[i], map.y[j])) continue;
      ++best.feasible_nodes;
      const double v = map.values(static_cast<Eigen::Index>(i), static_cast<Eigen::Index>(j));
      if (!std::isfinite(v)) {
        ++best.non_finite;
        continue;
      }
      if (!best.found || v < best.value) {
        best.found = true;
        best.value = v;
        best.i = i;
        best.j = j;
      }
    }
  }
  if (best.feasible_nodes == 0) {
    throw std::invalid_argument("constrained_optimum: the feasible field contains none of the " +
                                std::to_string(map.x.size()) + " x " +
                                std::to_string(map.y.size()) + " grid nodes");
  }
  if (!best.found) return best;
  best.x = map.x[best.i];
  best.y = map.y[best.j];
  best.on_grid_edge = best.i == 0 || best.i + 1 == map.x.size() || best.j == 0 ||
                      best.j + 1 == map.y.size();
  for (const int step : {-1, 1}) {
    double c = 0.0;
    if (neighbour(map.x, best.i, step, c) && !feasible(c, best.y)) best.on_field_boundary = true;
    if (neighbour(map.y, best.j, step, c) && !feasible(best.x, c)) best.on_field_boundary = true;
  }
  return best;
}

namespace {

// @throws std::invalid_argument for an empty response, a degenerate segment or bad options.
void check_segment(const std::function<double(double, double)>& response, const Eigen::Vector2d& start,
                   const Eigen::Vector2d& end, const LineSearchOptions& options) {
  if (!response) throw std::invalid_argument("minimize_on_segment: the response function is empty");
  if (!start.allFinite() || !end.allFinite()) {
    throw std::invalid_argument("minimize_on_segment: segment (" + detail::format(start.x()) +
                                ", " + detail::format(start.y()) + ") to (" +
                                detail::format(end.x()) + ", " + detail::format(end.y()) +
                                ") must have finite coordinates");
  }
  if (!((end - start).norm() > 0.0)) {
    throw std::invalid_argument("minimize_on_segment: segment from (" +
                                detail::format(start.x()) + ", " + detail::format(start.y()) +
                                ") to itself has zero length");
  }
  if (options.field_samples < 2) {
    throw std::invalid_argument("minimize_on_segment: field_samples = " +
                                std::to_string(options.field_samples) + " must be at least 2");
  }
  const double tolerance = options.golden.tolerance;
  if (!(tolerance > 0.0) || !std::isfinite(tolerance) || options.golden.max_iterations < 1) {
    throw std::invalid_argument("minimize_on_segment: tolerance = " + detail::format(tolerance) +
                                " must be positive and finite and max_iterations = " +
                                std::to_string(options.golden.max_iterations) +
                                " at least 1");
  }
}

// The abscissae of s->size() samples spread over [0, length], and whether each lies in the field.
void sample_field(double length, const std::function<bool(double)>& feasible, std::vector<double>* s,
                  std::vector<bool>* inside) {
  const std::size_t n = s->size();
  for (std::size_t k = 0; k < n; ++k) {
    (*s)[k] = k + 1 == n ? length : length * static_cast<double>(k) / static_cast<double>(n - 1);
    (*inside)[k] = feasible((*s)[k]);
  }
}

// Counts the interval's minimum `m` and keeps it when it beats the best so far.
void keep_if_better(const ScalarMinimum& m, bool clipped_lo, bool clipped_hi, double* best_key, SegmentMinimum* best) {
  ++best->intervals;
  best->converged = best->converged && m.converged;
  if (!(detail::minimisation_key(m.value) < *best_key)) return;
  *best_key = detail::minimisation_key(m.value);
  best->found = true;
  best->s = m.argmin;
  best->value = m.value;
  best->on_field_boundary = (clipped_lo && m.at_lower_end) || (clipped_hi && m.at_upper_end);
  best->at_segment_end = (!clipped_lo && m.at_lower_end) || (!clipped_hi && m.at_upper_end);
}

}  // namespace

SegmentMinimum minimize_on_segment(const std::function<double(double, double)>& response,
                                   const Eigen::Vector2d& start, const Eigen::Vector2d& end,
                                   const CellPredicate& field, const LineSearchOptions& options) {
  check_segment(response, start, end, options);
  const double length = (end - start).norm();
  const double tolerance = options.golden.tolerance;
  const Eigen::Vector2d direction = (end - start) / length;
  auto point = [&](double s) -> Eigen::Vector2d { return start + s * direction; };
  auto feasible = [&](double s) {
    const Eigen::Vector2d p = point(s);
    return !field || field(p.x(), p.y());
  };
  auto along = [&](double s) {
    const Eigen::Vector2d p = point(s);
    return response(p.x(), p.y());
  };
  // Edge of the field between an infeasible s_out and a feasible s_in, on the feasible side.
  auto field_edge = [&](double s_out, double s_in) {
    for (int k = 0; k < kMaxBisections && std::fabs(s_in - s_out) > tolerance; ++k) {
      const double mid = 0.5 * (s_in + s_out);
      (feasible(mid) ? s_in : s_out) = mid;
    }
    return s_in;
  };

  const std::size_t n = options.field_samples;
  std::vector<double> s(n);
  std::vector<bool> inside(n);
  sample_field(length, feasible, &s, &inside);

  SegmentMinimum best;
  best.converged = true;
  double best_key = std::numeric_limits<double>::infinity();
  for (std::size_t k = 0; k < n;) {
    if (!inside[k]) {
      ++k;
      continue;
    }
    std::size_t last = k;
    while (last + 1 < n && inside[last + 1]) ++last;
    const bool clipped_lo = k > 0;
    const bool clipped_hi = last + 1 < n;
    const double lo = clipped_lo ? field_edge(s[k - 1], s[k]) : 0.0;
    const double hi = clipped_hi ? field_edge(s[last + 1], s[last]) : length;
    const ScalarMinimum m = golden_section_minimize(along, lo, hi, options.golden);
    keep_if_better(m, clipped_lo, clipped_hi, &best_key, &best);
    k = last + 1;
  }
  if (best.found) {
    const Eigen::Vector2d p = point(best.s);
    best.x = p.x();
    best.y = p.y();
  }
  return best;
}

SegmentMinimum minimize_on_origin_line(const std::function<double(double, double)>& response,
                                       double slope, double x_lo, double x_hi,
                                       const CellPredicate& field, const LineSearchOptions& options) {
  if (!std::isfinite(slope) || !std::isfinite(x_lo) || !std::isfinite(x_hi) || !(x_lo < x_hi)) {
    throw std::invalid_argument("minimize_on_origin_line: x_lo = " + detail::format(x_lo) +
                                " must be below x_hi = " + detail::format(x_hi) +
                                " and both, and slope = " + detail::format(slope) +
                                ", must be finite");
  }
  return minimize_on_segment(response, Eigen::Vector2d(x_lo, slope * x_lo),
                             Eigen::Vector2d(x_hi, slope * x_hi), field, options);
}

}  // namespace cdpr::sensitivity
