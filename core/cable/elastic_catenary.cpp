#include "core/cable/elastic_catenary.hpp"

#include <fmt/format.h>

#include <Eigen/LU>

#include <array>
#include <cmath>
#include <stdexcept>
#include <string>

#include "core/math/scalar.hpp"

namespace cdpr::core {

namespace {

using Jet2 = ceres::Jet<double, 2>;

template <typename T>
Vec2T<T> point_at(const CatenaryCable& c, const T& H, const T& Ve, double s) {
  return catenary_point_t<T>(T(c.unstretched_length), c.axial_stiffness, c.weight_per_length, H, Ve, T(s));
}

void require(bool ok, const std::string& what, double value, const char* limit) {
  if (!ok) throw std::invalid_argument(fmt::format("catenary: {} = {} must be {}", what, value, limit));
}

// The inextensible catenary's (H, V_e) through the two points (Peyrot and Goulois, 1979), or
// the straight elastic cable's when the chord is longer than the cable.
CatenaryForces starting_forces(const CatenaryCable& c, double x, double z) {
  const double L0 = c.unstretched_length, w = c.weight_per_length;
  const double chord = std::hypot(x, z);
  if (chord >= L0 || w == 0.0) {
    const double t = c.axial_stiffness * std::max(chord / L0 - 1.0, 1e-6);
    return {std::max(t * x / chord, 1e-9 * t), t * z / chord + 0.5 * w * L0};
  }
  const double lambda = x > 1e-9 * L0 ? std::sqrt(3.0 * ((L0 * L0 - z * z) / (x * x) - 1.0)) : 1e6;
  return {std::abs(w * x / (2.0 * lambda)), 0.5 * w * (z / std::tanh(lambda) + L0)};
}

// The hanging vertical cable (x_e = 0, H = 0): V(0) from the stretch, if it pulls all along.
CatenarySolution vertical_cable(const CatenaryCable& c, double z) {
  const double L0 = c.unstretched_length, w = c.weight_per_length, EA = c.axial_stiffness;
  const double V0 = ((z - L0) * EA - 0.5 * w * L0 * L0) / L0;
  CatenarySolution out;
  out.forces = {0.0, V0 + w * L0};
  out.status = V0 >= 0.0 ? CatenaryStatus::kConverged : CatenaryStatus::kNotConverged;
  return out;
}

}  // namespace

Eigen::Vector2d catenary_point(const CatenaryCable& cable, const CatenaryForces& forces, double s) {
  if (forces.horizontal == 0.0) {  // vertical: z(s) only
    const double V0 = forces.vertical_end - cable.weight_per_length * cable.unstretched_length;
    return {0.0, s + (V0 * s + 0.5 * cable.weight_per_length * s * s) / cable.axial_stiffness};
  }
  return point_at<double>(cable, forces.horizontal, forces.vertical_end, s);
}

CatenarySolution solve_catenary(const CatenaryCable& c, double x_end, double z_end) {
  require(c.unstretched_length > 0.0 && std::isfinite(c.unstretched_length), "unstretched length L0 (m)", c.unstretched_length, "> 0");
  require(c.axial_stiffness > 0.0 && std::isfinite(c.axial_stiffness), "axial stiffness E S (N)", c.axial_stiffness, "> 0");
  require(c.weight_per_length >= 0.0 && std::isfinite(c.weight_per_length), "weight per length w (N/m)", c.weight_per_length, ">= 0");
  require(x_end >= 0.0 && std::isfinite(x_end), "horizontal span x_e (m)", x_end, ">= 0");
  require(std::isfinite(z_end), "vertical span z_e (m)", z_end, "finite");
  if (x_end == 0.0) return vertical_cable(c, z_end);
  const Eigen::Vector2d target(x_end, z_end);
  const double tolerance = 1e-12 * std::max(1.0, target.norm());
  CatenarySolution out;
  out.forces = starting_forces(c, x_end, z_end);
  // An Eigen::Vector2d, not the expression: that would refer to point_at's temporary.
  const auto residual = [&](const CatenaryForces& f) -> Eigen::Vector2d {
    return point_at<double>(c, f.horizontal, f.vertical_end, c.unstretched_length) - target;
  };
  Eigen::Vector2d r = residual(out.forces);
  for (out.iterations = 0; out.iterations < 100 && r.norm() > tolerance; ++out.iterations) {
    const Vec2T<Jet2> p = point_at<Jet2>(c, Jet2(out.forces.horizontal, 0), Jet2(out.forces.vertical_end, 1), c.unstretched_length);
    Eigen::Matrix2d J;
    J << p.x().v.transpose(), p.y().v.transpose();
    const Eigen::Vector2d step = -J.partialPivLu().solve(r);
    if (!step.allFinite()) break;
    // Halve the step until H stays > 0 and the residual falls.
    double t = 1.0;
    CatenaryForces next;
    Eigen::Vector2d r_next;
    for (int halvings = 0; halvings < 60; ++halvings, t *= 0.5) {
      next = {out.forces.horizontal + t * step.x(), out.forces.vertical_end + t * step.y()};
      if (next.horizontal <= 0.0) continue;
      r_next = residual(next);
      if (r_next.norm() < r.norm()) break;
    }
    if (!(next.horizontal > 0.0) || !(r_next.norm() < r.norm())) break;
    out.forces = next;
    r = r_next;
  }
  out.residual = r.norm();
  out.status = out.residual <= tolerance ? CatenaryStatus::kConverged : CatenaryStatus::kNotConverged;
  return out;
}

std::vector<Eigen::Vector2d> catenary_curve(const CatenaryCable& cable, const CatenaryForces& forces, int count) {
  std::vector<Eigen::Vector2d> points;
  for (int k = 0; k < count; ++k) points.push_back(catenary_point(cable, forces, cable.unstretched_length * k / std::max(1, count - 1)));
  return points;
}

}  // namespace cdpr::core
