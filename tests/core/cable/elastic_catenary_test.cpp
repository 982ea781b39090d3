// The elastic catenary (core/cable/elastic_catenary.hpp) against the cable's equilibrium integrated
// independently: the ODE dx/ds = H/(E S) + H/T, dz/ds = V/(E S) + V/T along the unstretched
// length, V(s) = V_e - w (L0 - s), by Boost.Odeint's Dormand-Prince stepper at 1e-15, and
// Irvine's closed form written out; then the solver, given only the end point, finds the same
// forces and the same curve.
#include <catch2/catch.hpp>

#include <array>
#include <boost/numeric/odeint.hpp>
#include <cmath>
#include <vector>

#include "core/cable/elastic_catenary.hpp"

using namespace cdpr;
using Catch::Matchers::Contains;

namespace {

struct CatenaryCase {
  const char* name;
  core::CatenaryCable cable;
  core::CatenaryForces forces;
};

// The curve at `count` equal steps of s, integrated.
std::vector<Eigen::Vector2d> integrated_curve(const CatenaryCase& c, int count) {
  using State = std::array<double, 2>;
  const double H = c.forces.horizontal, Ve = c.forces.vertical_end;
  const double w = c.cable.weight_per_length, EA = c.cable.axial_stiffness, L0 = c.cable.unstretched_length;
  const auto rhs = [&](const State&, State& d, double s) {
    const double V = Ve - w * (L0 - s), T = std::hypot(H, V);
    d[0] = H / EA + H / T;
    d[1] = V / EA + V / T;
  };
  std::vector<double> at;
  for (int k = 0; k < count; ++k) at.push_back(L0 * k / (count - 1));
  std::vector<Eigen::Vector2d> out;
  State x{0.0, 0.0};
  namespace odeint = boost::numeric::odeint;
  odeint::integrate_times(odeint::make_dense_output(1e-15, 1e-15, odeint::runge_kutta_dopri5<State>()), rhs, x, at.begin(),
                          at.end(), 1e-3, [&](const State& s, double) { out.emplace_back(s[0], s[1]); });
  return out;
}

// 4 mm steel (0.0625 kg/m, E S = 1.28 MN), CoGiRo's 6 mm over 15 m, a nearly vertical cable, a
// nearly slack one, and one without weight.
const std::vector<CatenaryCase> kCases = {
    {"4 mm steel, 6 m", {6.0, 1.284e6, 0.0625 * 9.81}, {200.0, 300.0}},
    {"6 mm steel, 15 m, end below", {15.0, 3.11e6, 0.13 * 9.81}, {300.0, -80.0}},
    {"nearly vertical", {10.0, 1.284e6, 0.0625 * 9.81}, {1e-3, 500.0}},
    {"nearly slack", {10.0, 1.284e6, 0.0625 * 9.81}, {0.5, 3.0}},
    {"weightless", {5.0, 1.284e6, 0.0}, {150.0, 250.0}},
};

}  // namespace

TEST_CASE("Elastic catenary: the solver finds the integrated cable's forces and curve", "[catenary]") {
  for (const CatenaryCase& c : kCases) {
    INFO(c.name);
    const std::vector<Eigen::Vector2d> curve = integrated_curve(c, 20);
    const core::CatenarySolution solved = core::solve_catenary(c.cable, curve.back().x(), curve.back().y());
    REQUIRE(solved.status == core::CatenaryStatus::kConverged);
    const double size = std::hypot(c.forces.horizontal, c.forces.vertical_end);
    CHECK(std::abs(solved.forces.horizontal - c.forces.horizontal) <= 1e-8 * size);
    CHECK(std::abs(solved.forces.vertical_end - c.forces.vertical_end) <= 1e-8 * size);
    const std::vector<Eigen::Vector2d> points = core::catenary_curve(c.cable, solved.forces, 20);
    for (std::size_t k = 0; k < points.size(); ++k) CHECK((points[k] - curve[k]).norm() <= 1e-9);
  }
}

TEST_CASE("Elastic catenary: Irvine's closed form, written out with its 1 / w, gives the same curve", "[catenary]") {
  // x(s) = H s / (E S) + (H / w) (asinh(V(s) / H) - asinh(V(0) / H)),
  // z(s) = (V(0) s + w s^2 / 2) / (E S) + (sqrt(H^2 + V(s)^2) - sqrt(H^2 + V(0)^2)) / w.
  for (const CatenaryCase& c : kCases) {
    const double w = c.cable.weight_per_length, EA = c.cable.axial_stiffness, L0 = c.cable.unstretched_length;
    if (w == 0.0) continue;  // the closed form divides by w
    INFO(c.name);
    const double H = c.forces.horizontal, V0 = c.forces.vertical_end - w * L0;
    const auto irvine = [&](double s) {
      const double Vs = V0 + w * s;
      return Eigen::Vector2d(H * s / EA + H / w * (std::asinh(Vs / H) - std::asinh(V0 / H)),
                             (V0 * s + 0.5 * w * s * s) / EA + (std::hypot(H, Vs) - std::hypot(H, V0)) / w);
    };
    const Eigen::Vector2d end = irvine(L0);
    const core::CatenarySolution solved = core::solve_catenary(c.cable, end.x(), end.y());
    REQUIRE(solved.status == core::CatenaryStatus::kConverged);
    const double size = std::hypot(H, c.forces.vertical_end);
    CHECK(std::abs(solved.forces.horizontal - H) <= 1e-8 * size);
    CHECK(std::abs(solved.forces.vertical_end - c.forces.vertical_end) <= 1e-8 * size);
    const std::vector<Eigen::Vector2d> points = core::catenary_curve(c.cable, solved.forces, 20);
    for (std::size_t k = 0; k < points.size(); ++k) CHECK((points[k] - irvine(L0 * k / 19.0)).norm() <= 1e-9);
  }
}

TEST_CASE("Elastic catenary: without weight it is the straight elastic cable", "[catenary]") {
  // The chord 5 m stretched by T L0 / (E S): T = |end| E S / L0 - E S, along the chord.
  const core::CatenaryCable cable{5.0, 1.284e6, 0.0};
  const Eigen::Vector2d end = 5.002 * Eigen::Vector2d(0.6, 0.8);
  const double T = (end.norm() / cable.unstretched_length - 1.0) * cable.axial_stiffness;
  for (const double w : {0.0, 1e-12, 1e-6}) {
    core::CatenaryCable light = cable;
    light.weight_per_length = w;
    const core::CatenarySolution s = core::solve_catenary(light, end.x(), end.y());
    REQUIRE(s.status == core::CatenaryStatus::kConverged);
    INFO("w = " << w);
    CHECK(std::abs(s.forces.horizontal - 0.6 * T) <= 1e-8 * T + 3 * w * cable.unstretched_length);
    CHECK(std::abs(s.forces.vertical_end - 0.8 * T) <= 1e-8 * T + 3 * w * cable.unstretched_length);
  }
}

TEST_CASE("Elastic catenary: a vertical cable, and bad input named", "[catenary]") {
  const core::CatenaryCable cable{10.0, 1.284e6, 0.6};
  // Hanging straight down from the end: stretched by its own weight and V(0).
  const double V0 = 100.0, z = 10.0 + (V0 * 10.0 + 0.5 * 0.6 * 100.0) / cable.axial_stiffness;
  const core::CatenarySolution vertical = core::solve_catenary(cable, 0.0, z);
  REQUIRE(vertical.status == core::CatenaryStatus::kConverged);
  CHECK(std::abs(vertical.forces.vertical_end - (V0 + 6.0)) < 1e-6);
  CHECK(std::abs(core::catenary_point(cable, vertical.forces, 10.0).y() - z) < 1e-12);
  CHECK_THROWS_WITH(core::solve_catenary({10.0, 1e6, -0.1}, 5.0, 5.0), Contains("weight per length w (N/m) = -0.1"));
  CHECK_THROWS_WITH(core::solve_catenary({10.0, 1e6, std::nan("")}, 5.0, 5.0), Contains("weight per length"));
  CHECK_THROWS_WITH(core::solve_catenary({0.0, 1e6, 0.1}, 5.0, 5.0), Contains("unstretched length L0 (m) = 0"));
  CHECK_THROWS_WITH(core::solve_catenary({10.0, 1e6, 0.1}, -1.0, 5.0), Contains("horizontal span x_e (m) = -1"));
  // A weightless cable longer than the chord holds no tension: no catenary, a status.
  CHECK(core::solve_catenary({10.0, 1e6, 0.0}, 3.0, 4.0).status == core::CatenaryStatus::kNotConverged);
}
