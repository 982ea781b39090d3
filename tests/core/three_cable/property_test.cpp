// Properties that must hold for any robot, not only the paper's: on random robots and
// random desired poses, every feasible solve balances the weight with elastic cables of
// the commanded lengths and keeps its tensions within the limits; so does the all-cable
// equilibrium, with its slack cables at zero.
#include <catch2/catch.hpp>

#include <cmath>

#include "core/every_cable/every_cable_equilibrium.hpp"
#include "core/three_cable/point_evaluation.hpp"
#include "core/robot/random_points.hpp"
#include "tests/core/test_robots.hpp"

using namespace cdpr;
using core::Vec3;

namespace {

struct Balance {
  Vec3 force = Vec3::Zero();   ///< net force on the platform, N: w_ext - sum t_i u_Ei
  double worst_stretch = 0.0;  ///< largest |L_TE - L0 - t L0 / (E S)|, m
};

Balance balance(const core::Robot& robot, const Vec3& p_des, const Vec3& p, const std::vector<int>& cables,
                const std::vector<double>& tensions) {
  Balance b;
  b.force = robot.external_force();
  for (std::size_t k = 0; k < cables.size(); ++k) {
    const auto i = static_cast<std::size_t>(cables[k]);
    const auto g = core::cable_geometry<double>(robot.pulleys[i], robot.winches[i], robot.pulley, p);
    REQUIRE(g.valid());
    b.force -= tensions[k] * g.u_E;  // the cable pulls the platform towards D_i: -t u_E
    const double L0 = core::standard_length<double>(robot.pulleys[i], robot.winches[i], p_des);
    if (tensions[k] > 0.0) {
      b.worst_stretch = std::max(b.worst_stretch, std::abs(g.L_TE - L0 - tensions[k] * L0 / robot.axial_stiffness(cables[k])));
    }
  }
  return b;
}

}  // namespace

TEST_CASE("Properties: on random robots a feasible DEGM_E solve balances the weight within the tension limits", "[core][properties]") {
  int feasible = 0, tried = 0;
  for (std::uint64_t seed = 1; seed <= 25; ++seed) {
    const core::Robot robot = test::random_robot(seed);
    for (const Vec3& p : core::random_frame_points(robot, 40, seed)) {
      const core::PointResult r = core::evaluate_point(robot, p, {});
      ++tried;
      if (!r.feasible()) continue;
      ++feasible;
      const core::SetResult& s = r.chosen();
      const Balance b = balance(robot, p, s.p, {s.set[0], s.set[1], s.set[2]}, {s.tensions[0], s.tensions[1], s.tensions[2]});
      INFO("robot " << seed << " (" << core::to_string(robot.pulley.joint) << ") at " << p.transpose());
      CHECK(b.force.norm() <= 1e-6 * robot.platform_mass * robot.gravity);
      CHECK(b.worst_stretch <= 1e-8);
      CHECK(s.tensions.maxCoeff() <= robot.cable.max_tension);
      CHECK(s.error == Approx((s.p - p).norm()).epsilon(1e-12));
    }
  }
  CHECK(feasible > tried / 4);
}

TEST_CASE("Properties: on random robots the all-cable equilibrium balances the weight, slack cables at zero", "[core][properties][all_cables]") {
  int feasible = 0, tried = 0;
  for (std::uint64_t seed = 1; seed <= 25; ++seed) {
    const core::Robot robot = test::random_robot(seed);
    for (const Vec3& p : core::random_frame_points(robot, 20, seed + 100)) {
      const core::EveryCableResult r = core::solve_every_cable(robot, p, {});
      ++tried;
      if (!r.feasible()) continue;
      ++feasible;
      std::vector<int> cables;
      for (int i = 0; i < robot.cable_count(); ++i) cables.push_back(i);
      const Balance b = balance(robot, p, r.p, cables, r.tensions);
      INFO("robot " << seed << " (" << core::to_string(robot.pulley.joint) << ") at " << p.transpose());
      CHECK(b.force.norm() <= core::kForceTolerance * 1.0001);
      CHECK(b.worst_stretch <= 1e-8);
      for (int i = 0; i < robot.cable_count(); ++i) {
        const bool slack = std::find(r.slack.begin(), r.slack.end(), i) != r.slack.end();
        CHECK((r.tensions[static_cast<std::size_t>(i)] == 0.0) == slack);
        CHECK(r.tensions[static_cast<std::size_t>(i)] <= robot.cable.max_tension);
      }
    }
  }
  CHECK(feasible > tried / 4);
}
