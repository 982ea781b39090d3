#include "sensitivity/crossings.hpp"

#include <cmath>
#include <stdexcept>
#include <string>

#include "sensitivity/detail/checks.hpp"

namespace cdpr::sensitivity {
namespace {

int sign(double v) { return (v > 0.0) - (v < 0.0); }

}  // namespace

Crossings find_crossings(const std::vector<double>& s, const Eigen::VectorXd& y1,
                         const Eigen::VectorXd& y2) {
  if (s.size() < 2) {
    throw std::invalid_argument("find_crossings: s has " + std::to_string(s.size()) +
                                " value(s); at least 2 are required");
  }
  detail::check_strictly_increasing("find_crossings: s", s);
  detail::check_same_size("find_crossings", "s", s.size(), "y1",
                          static_cast<std::size_t>(y1.size()));
  detail::check_same_size("find_crossings", "s", s.size(), "y2",
                          static_cast<std::size_t>(y2.size()));
  const std::size_t n = s.size();
  auto index = [](std::size_t k) { return static_cast<Eigen::Index>(k); };
  auto difference = [&](std::size_t k) { return y1(index(k)) - y2(index(k)); };
  auto finite = [&](std::size_t k) { return std::isfinite(y1(index(k))) && std::isfinite(y2(index(k))); };
  // Sign of the nearest non-zero finite difference from node k stepping by `step`
  // (0 if a non-finite sample or the end comes first).
  auto side_sign = [&](std::size_t k, int step) {
    while (true) {
      if (step < 0 && k == 0) return 0;
      if (step > 0 && k + 1 == n) return 0;
      k = step < 0 ? k - 1 : k + 1;
      if (!finite(k)) return 0;
      const int sg = sign(difference(k));
      if (sg != 0) return sg;
    }
  };

  Crossings result;
  for (std::size_t k = 0; k < n; ++k) {
    if (k + 1 < n && !(finite(k) && finite(k + 1))) ++result.skipped_segments;
    if (!finite(k)) continue;
    const double d0 = difference(k);
    if (d0 == 0.0) {
      Crossing c;
      c.s = s[k];
      c.y = y1(index(k));
      c.segment = k;
      c.at_node = true;
      const int before = side_sign(k, -1);
      const int after = side_sign(k, +1);
      c.direction = before != 0 && after != 0 && before != after ? after : 0;
      result.points.push_back(c);
      continue;
    }
    if (k + 1 == n || !finite(k + 1)) continue;
    const double d1 = difference(k + 1);
    if (sign(d0) * sign(d1) >= 0) continue;
    const double w = d0 / (d0 - d1);
    Crossing c;
    c.s = s[k] + (s[k + 1] - s[k]) * w;
    c.y = y1(index(k)) + (y1(index(k + 1)) - y1(index(k))) * w;
    c.segment = k;
    c.direction = sign(d1);
    result.points.push_back(c);
  }
  return result;
}

Crossings find_crossings(const Sweep1D& curve1, const Sweep1D& curve2) {
  detail::check_same_size("find_crossings", "curve1 s", curve1.x.size(), "curve2 s",
                          curve2.x.size());
  for (std::size_t k = 0; k < curve1.x.size(); ++k) {
    if (curve1.x[k] != curve2.x[k]) {
      throw std::invalid_argument("find_crossings: the curves are sampled on different grids (s[" +
                                  std::to_string(k) + "] = " + detail::format(curve1.x[k]) +
                                  " vs " + detail::format(curve2.x[k]) + ")");
    }
  }
  return find_crossings(curve1.x, curve1.values, curve2.values);
}

}  // namespace cdpr::sensitivity
