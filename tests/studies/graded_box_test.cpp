// The graded box of the every-cable index: its faces exact, its Jacobian the derivative of its
// map, and the lattice rule on it exact for the volume and accurate on a face layer where the
// same points uniform in x are not.
#include <catch2/catch.hpp>

#include <cmath>

#include "sensitivity/lattice_rule.hpp"
#include "studies/index/graded_box.hpp"

using namespace cdpr;
using core::Vec3;

namespace {

const core::AxisBox kCogiroRwC{Vec3(-7.12, -4.88, 0.59), Vec3(7.13, 4.98, 3.9)};

// The rank-1 lattice rule of N points over the box, of f(x) dx, in the graded coordinates
// (graded) or in x itself (uniform).
template <typename F>
double lattice_integral(const core::AxisBox& box, std::int64_t n, bool graded, F f) {
  const studies::GradedBox g(box);
  const sensitivity::RankOneLattice lattice = sensitivity::embedded_lattice(n, {1.0, 0.5, 0.05});
  double sum = 0.0;
  for (std::int64_t k = 0; k < n; ++k) {
    const Eigen::VectorXd p = lattice.point(k);
    const Vec3 u(p[0], p[1], p[2]);
    const Vec3 x = graded ? g.position(u) : Vec3(box.min + u.cwiseProduct(box.max - box.min));
    sum += f(x) * (graded ? g.jacobian(u) : box.volume());
  }
  return sum / static_cast<double>(n);
}

}  // namespace

TEST_CASE("Graded box: u = 0 and 1 are the box's faces exactly, and the points crowd towards them",
          "[studies][index][graded]") {
  const studies::GradedBox g(kCogiroRwC);
  CHECK(g.position(Vec3::Zero()) == kCogiroRwC.min);
  CHECK(g.position(Vec3::Ones()) == kCogiroRwC.max);
  const Vec3 centre = g.position(Vec3::Constant(0.5));
  CHECK((centre - 0.5 * (kCogiroRwC.min + kCogiroRwC.max)).norm() < 1e-12);
  const double first = g.position(Vec3(1.0 / 12.0, 0.0, 0.0)).x() - kCogiroRwC.min.x();
  CHECK(first < 0.1 * (kCogiroRwC.max.x() - kCogiroRwC.min.x()) / 12.0);
  CHECK(first > 0.0);
}

TEST_CASE("Graded box: the Jacobian is the map's derivative", "[studies][index][graded]") {
  const studies::GradedBox g(kCogiroRwC);
  const double step = 1e-5;
  for (const Vec3& u : {Vec3(0.1, 0.5, 0.9), Vec3(0.37, 0.02, 0.71), Vec3(0.5, 0.5, 0.5)}) {
    double numeric = 1.0;
    for (int k = 0; k < 3; ++k) {
      const Vec3 e = Vec3::Unit(k) * step;
      numeric *= (g.position(u + e)[k] - g.position(u - e)[k]) / (2.0 * step);
    }
    INFO("u = " << u.transpose());
    CHECK(g.jacobian(u) == Approx(numeric).epsilon(1e-6));
  }
  CHECK(g.jacobian(Vec3::Zero()) == 0.0);  // the faces carry no weight
}

TEST_CASE("Graded box: a lattice rule on it gives the box's volume and a face layer's integral",
          "[studies][index][graded]") {
  // The Jacobian is a trigonometric polynomial of degree 1 per axis, integrated exactly.
  for (std::int64_t n : {124, 2196}) {
    CHECK(lattice_integral(kCogiroRwC, n, true, [](const Vec3&) { return 1.0; }) == Approx(kCogiroRwC.volume()).epsilon(1e-12));
  }
  // A layer 2 % of the box thick along the face x = min: on the graded points within 0.1 %;
  // the same points uniform in x are off by far more (the integrand is not periodic there).
  const double width = 0.02 * (kCogiroRwC.max.x() - kCogiroRwC.min.x());
  const auto layer = [&](const Vec3& x) { return std::exp(-(x.x() - kCogiroRwC.min.x()) / width); };
  const double exact = width * (1.0 - std::exp(-(kCogiroRwC.max.x() - kCogiroRwC.min.x()) / width)) *
                       (kCogiroRwC.max - kCogiroRwC.min).tail<2>().prod();
  const double graded = lattice_integral(kCogiroRwC, 2196, true, layer);
  const double uniform = lattice_integral(kCogiroRwC, 2196, false, layer);
  INFO("exact " << exact << ", graded " << graded << ", uniform " << uniform);
  CHECK(std::abs(graded / exact - 1.0) < 1e-3);
  CHECK(std::abs(uniform / exact - 1.0) > 10 * std::abs(graded / exact - 1.0));
}
