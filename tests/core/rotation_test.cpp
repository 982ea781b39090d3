// The rotation vector of the orientation error: its norm is the angle, its exponential the
// relative rotation, for small, large and nearly half-turn rotations.
#include <catch2/catch.hpp>

#include <cmath>
#include <random>

#include "core/rotation.hpp"

using cdpr::core::Mat3;
using cdpr::core::Vec3;

TEST_CASE("orientation error vector: its norm is the angle and its exponential the rotation", "[rotation]") {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> angle(-1.4, 1.4);
  for (double scale : {1e-9, 1e-4, 0.3, 1.0, 3.1}) {
    for (int trial = 0; trial < 50; ++trial) {
      const Mat3 R_des = cdpr::core::rotation_from_rpy(Vec3(angle(rng), angle(rng), angle(rng)));
      Vec3 w(angle(rng), angle(rng), angle(rng));
      w *= scale / w.norm();
      const Mat3 R = R_des * cdpr::core::rotation_exp(w);
      const Vec3 v = cdpr::core::orientation_error_vector(R_des, R);
      INFO("scale " << scale << ", trial " << trial);
      CHECK(v.norm() == Approx(cdpr::core::orientation_error(R_des, R)).epsilon(1e-9).margin(1e-15));
      CHECK((v - w).norm() <= 1e-9 * std::max(1.0, w.norm()));
    }
  }
}
