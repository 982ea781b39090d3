#include "core/math/rotation.hpp"

#include <catch2/catch.hpp>
#include <cmath>

#include "core/robot/random_points.hpp"

using namespace cdpr;

namespace {

core::Vec3 rotation_draw(std::uint64_t i, double size) {
  core::Vec3 w;
  for (int k = 0; k < 3; ++k) w[k] = size * (2.0 * core::keyed_uniform(91, i, static_cast<std::uint64_t>(k)) - 1.0);
  return w;
}

}  // namespace

TEST_CASE("rotation log: the inverse of exp from the identity to near pi", "[rotation]") {
  for (std::uint64_t i = 0; i < 200; ++i) {
    for (double size : {1e-9, 1e-4, 0.3, 1.7}) {
      const core::Vec3 w = rotation_draw(i, size);
      const core::Vec3 back = core::rotation_log(core::rotation_exp(w));
      CHECK((back - w).norm() <= 1e-12 * std::max(1.0, w.norm()) + 1e-22);
    }
  }
  // Just below pi the log is still unique (the quaternion's scalar part ~5e-8).
  const core::Vec3 w = (M_PI - 1e-7) * core::Vec3(1.0, 2.0, -2.0).normalized();
  CHECK((core::rotation_log(core::rotation_exp(w)) - w).norm() < 1e-8);
}

TEST_CASE("rotation log: its norm is the orientation error", "[rotation]") {
  for (std::uint64_t i = 0; i < 50; ++i) {
    const core::Mat3 A = core::rotation_exp(rotation_draw(i, 1.0));
    const core::Mat3 B = core::rotation_exp(rotation_draw(i + 1000, 1.0));
    CHECK(std::abs(core::rotation_log(A.transpose() * B).norm() - core::orientation_error(A, B)) < 1e-12);
  }
}

TEST_CASE("rotation log: a local rotation moves it by the inverse right Jacobian", "[rotation]") {
  // d/dw log(A exp([w]x)) at w = 0 is Jr(log A)^-1: calibration's orientation residual.
  for (std::uint64_t i = 0; i < 50; ++i) {
    const core::Mat3 A = core::rotation_exp(rotation_draw(i, 0.8));
    const core::Mat3 analytic = core::right_jacobian(core::rotation_log(A)).inverse();
    const double h = 1e-6;
    for (int k = 0; k < 3; ++k) {
      const core::Vec3 e = h * core::Vec3::Unit(k);
      const core::Vec3 numeric = (core::rotation_log(A * core::rotation_exp(e)) - core::rotation_log(A * core::rotation_exp(core::Vec3(-e)))) / (2 * h);
      CHECK((numeric - analytic.col(k)).norm() < 1e-8);
    }
  }
}
