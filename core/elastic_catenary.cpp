#include "core/elastic_catenary.hpp"

#include <fmt/format.h>

#include <array>
#include <cmath>
#include <stdexcept>
#include <string>

#include "core/scalar.hpp"

namespace cdpr::core {

namespace {

using Jet2 = ceres::Jet<double, 2>;

double asinh_of(double t) { return std::asinh(t); }
Jet2 asinh_of(const Jet2& t) {
  Jet2 r;
  r.a = std::asinh(t.a);
  r.v = t.v / std::sqrt(1.0 + t.a * t.a);
  return r;
}

// (H / w) (asinh(a) - asinh(b)) with a - b = w s / H: on a short interval the integral of
// 1 / sqrt(1 + t^2) by five-point Gauss-Legendre (exact to ~1e-16 below 0.1), so that w -> 0
// divides nothing by w.
template <typename T>
T horizontal_catenary_part(const T& H, const T& V0, double w, double s) {
  using std::sqrt;
  const T Vs = V0 + w * s;
  if (w * s >= 0.1 * value_of(H)) return H / w * (asinh_of(Vs / H) - asinh_of(V0 / H));
  static constexpr std::array<double, 5> nodes = {-0.9061798459386640, -0.5384693101056831, 0.0, 0.5384693101056831,
                                                  0.9061798459386640};
  static constexpr std::array<double, 5> weights = {0.2369268850561891, 0.4786286704993665, 0.5688888888888889,
                                                    0.4786286704993665, 0.2369268850561891};
  const T mid = (Vs + V0) / (2.0 * H), half = T(w * s) / (2.0 * H);
  T mean(0.0);
  for (std::size_t k = 0; k < nodes.size(); ++k) {
    const T t = mid + half * nodes[k];
    mean += 0.5 * weights[k] / sqrt(1.0 + t * t);
  }
  return s * mean;
}

template <typename T>
Vec2T<T> point_at(const CatenaryCable& c, const T& H, const T& Ve, double s) {
  using std::sqrt;
  const double w = c.weight_per_length, EA = c.axial_stiffness;
  const T V0 = Ve - w * c.unstretched_length;
  const T Vs = V0 + w * s;
  // (T(s) - T(0)) / w = s (V(s) + V(0)) / (T(s) + T(0)): the same without the division by w.
  const T vertical = s * (Vs + V0) / (sqrt(H * H + Vs * Vs) + sqrt(H * H + V0 * V0));
  return {H * s / EA + horizontal_catenary_part(H, V0, w, s), (V0 * s + 0.5 * w * s * s) / EA + vertical};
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
  const auto residual = [&](const CatenaryForces& f) { return point_at<double>(c, f.horizontal, f.vertical_end, c.unstretched_length) - target; };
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
