// The graded lattice of the every-cable index: its faces exact, its Jacobian the derivative
// of its map, and the trapezoid rule on it exact for the volume and accurate on a face layer
// where the uniform lattice is not.
#include <catch2/catch.hpp>

#include <cmath>

#include "studies/index/cell_sums.hpp"
#include "studies/index/graded_box.hpp"
#include "studies/index/quadratic_cell.hpp"

using namespace cdpr;
using core::Vec3;

namespace {

const core::AxisBox kCogiroRwC{Vec3(-7.12, -4.88, 0.59), Vec3(7.13, 4.98, 3.9)};

// The trapezoid rule over the box on a lattice of K cells per axis in the graded coordinates
// (graded) or in x itself (uniform), of f(x) dx.
template <typename F>
double lattice_trapezoid(const core::AxisBox& box, int cells, bool graded, F f) {
  const studies::GradedBox g(box);
  const core::GridSpec lattice = studies::surrogate_lattice(studies::unit_box(), cells);
  const std::array<double, 27> w = studies::trapezoid_weights();
  double sum = 0.0;
  for (const studies::QuadraticCell& cell : studies::lattice_cells(lattice, 1)) {
    const std::array<std::size_t, 27> nodes = cell.nodes(lattice);
    const double u_volume = cell.box(lattice).volume();
    for (std::size_t i = 0; i < 27; ++i) {
      const Vec3 u = lattice.node(nodes[i]);
      const Vec3 x = graded ? g.position(u) : Vec3(box.min + u.cwiseProduct(box.max - box.min));
      sum += w[i] * u_volume * f(x) * (graded ? g.jacobian(u) : box.volume());
    }
  }
  return sum;
}

}  // namespace

TEST_CASE("Graded box: the lattice's outer nodes are the box's corners, exactly", "[studies][index][graded]") {
  const studies::GradedBox g(kCogiroRwC);
  CHECK(g.position(Vec3::Zero()) == kCogiroRwC.min);
  CHECK(g.position(Vec3::Ones()) == kCogiroRwC.max);
  const Vec3 centre = g.position(Vec3::Constant(0.5));
  CHECK((centre - 0.5 * (kCogiroRwC.min + kCogiroRwC.max)).norm() < 1e-12);
  const core::AxisBox image = g.image(studies::unit_box());
  CHECK(image.min == kCogiroRwC.min);
  CHECK(image.max == kCogiroRwC.max);
  // the nodes crowd towards the faces: the first step is far below the uniform one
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

TEST_CASE("Graded box: the trapezoid rule gives the box's volume and a face layer's integral", "[studies][index][graded]") {
  for (int cells : {2, 6}) CHECK(lattice_trapezoid(kCogiroRwC, cells, true, [](const Vec3&) { return 1.0; }) == Approx(kCogiroRwC.volume()).epsilon(1e-12));
  // A layer 2 % of the box thick along the face x = min, where the uniform lattice gives the
  // face's node half a node spacing (4 % of the box): the graded rule is within 0.1 %, the
  // uniform one is twice the integral.
  const double width = 0.02 * (kCogiroRwC.max.x() - kCogiroRwC.min.x());
  const auto layer = [&](const Vec3& x) { return std::exp(-(x.x() - kCogiroRwC.min.x()) / width); };
  const double exact = width * (1.0 - std::exp(-(kCogiroRwC.max.x() - kCogiroRwC.min.x()) / width)) * (kCogiroRwC.max - kCogiroRwC.min).tail<2>().prod();
  const double graded = lattice_trapezoid(kCogiroRwC, 6, true, layer), uniform = lattice_trapezoid(kCogiroRwC, 6, false, layer);
  INFO("exact " << exact << ", graded " << graded << ", uniform " << uniform);
  CHECK(std::abs(graded / exact - 1.0) < 1e-3);
  CHECK(uniform / exact - 1.0 > 1.0);
}
