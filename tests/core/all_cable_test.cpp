// The all-cable elastic equilibrium (MODEL.md §8): for three cables it is DEGM_E wherever
// every tension is positive; for four it agrees with an independent implementation (the
// reference geometry, a finite-difference Newton solve of the force balance); stiff cables
// recover the rigid pulley error; bad input refused.
#include <catch2/catch.hpp>

#include <cmath>

#include "core/all_cable_equilibrium.hpp"
#include "core/random_points.hpp"
#include "tests/core/reference_model.hpp"
#include "tests/core/test_robots.hpp"

using namespace cdpr;
using core::Vec3;
using Catch::Matchers::Contains;

namespace {

reference::RefRobot reference_of(const core::Robot& robot) {
  reference::RefRobot r = robot.cable_count() == 3 ? reference::ref_cdpr3() : reference::ref_cdpr4();
  r.joint = robot.pulley.joint == core::Joint::kNone ? 0 : robot.pulley.joint == core::Joint::kSR ? 1 : 2;
  r.h = robot.pulley.lever_arm;
  r.r_p = robot.pulley.radius;
  r.E = robot.cable.young_modulus;
  r.mass = robot.platform_mass;
  return r;
}

// The force balance with the reference geometry: each cable pulls from its own tangent
// point D_i (built in 3-D, no pulley-plane angles), with the elastic law of MODEL.md §8.
Eigen::Vector3d reference_force(const reference::RefRobot& r, const Eigen::Vector3d& p, const std::vector<double>& L0) {
  const double area = 3.14159265358979323846 * r.diameter * r.diameter / 4.0;
  Eigen::Vector3d f(0.0, 0.0, r.mass * r.g);
  for (int i = 0; i < static_cast<int>(r.A.size()); ++i) {
    const double stretch = reference::ref_L_TE(r, i, p) - L0[static_cast<std::size_t>(i)];
    if (stretch <= 0.0) continue;
    const reference::detail::CableGeom g = reference::detail::cable(r, i, p);  // its own tangent point D
    f += r.E * area * stretch / L0[static_cast<std::size_t>(i)] * (p - g.D).normalized();
  }
  return f;
}

// Damped Newton with a finite-difference Jacobian, from p_des.
Eigen::Vector3d reference_equilibrium(const reference::RefRobot& r, const Eigen::Vector3d& p_des) {
  std::vector<double> L0;
  for (int i = 0; i < static_cast<int>(r.A.size()); ++i) L0.push_back(reference::ref_L_TS(r, i, p_des));
  // Start where three cables are taut: straight below p_des, in 1 mm steps.
  const auto taut = [&](const Eigen::Vector3d& q) {
    int n = 0;
    for (int i = 0; i < static_cast<int>(r.A.size()); ++i) n += reference::ref_L_TE(r, i, q) > L0[static_cast<std::size_t>(i)];
    return n;
  };
  Eigen::Vector3d p = p_des;
  while (taut(p) < 3 && p.z() > 0.01) p.z() -= 1e-3;
  for (int iteration = 0; iteration < 100; ++iteration) {
    const Eigen::Vector3d f = reference_force(r, p, L0);
    if (f.norm() < 1e-6) break;
    Eigen::Matrix3d J;
    for (int k = 0; k < 3; ++k) {
      Eigen::Vector3d e = Eigen::Vector3d::Zero();
      e[k] = 1e-6;
      J.col(k) = (reference_force(r, p + e, L0) - reference_force(r, p - e, L0)) / 2e-6;
    }
    Eigen::Vector3d step = J.fullPivLu().solve(-f);
    double scale = 1.0;
    while (scale > 1e-4 && !(reference_force(r, p + scale * step, L0).norm() < f.norm())) scale *= 0.5;
    p += scale * step;
  }
  return p;
}

}  // namespace

TEST_CASE("All cables: three cables give DEGM_E wherever every tension is positive", "[core][all_cables]") {
  for (core::Joint joint : {core::Joint::kSR, core::Joint::kDR}) {
    const core::Robot robot = test::make_robot("cdpr3", joint);
    const core::EvaluationOptions options;
    int compared = 0;
    for (const Vec3& p : core::random_frame_points(robot, 200, 7)) {
      const core::PointResult best3 = core::evaluate_point(robot, p, options);
      if (!best3.feasible() || best3.chosen().tensions.minCoeff() <= 0.0) continue;
      const core::AllCableResult all = core::solve_all_cables(robot, p, options);
      INFO(core::to_string(joint) << " at " << p.transpose() << ": " << core::to_string(all.status) << ", residual "
                                  << all.force_residual << " N at " << all.p.transpose() << ", best3 "
                                  << best3.chosen().p.transpose());
      REQUIRE(all.feasible());
      CHECK((all.p - best3.chosen().p).norm() < 1e-8);
      CHECK(all.force_residual <= core::kForceTolerance);
      CHECK(all.slack.empty());
      for (int k = 0; k < 3; ++k) CHECK(all.tensions[static_cast<std::size_t>(k)] == Approx(best3.chosen().tensions[k]).epsilon(1e-6));
      ++compared;
    }
    CHECK(compared > 100);
  }
}

TEST_CASE("All cables: four cables agree with an independent implementation", "[core][all_cables]") {
  for (core::Joint joint : {core::Joint::kSR, core::Joint::kDR}) {
    core::Robot robot = test::make_robot("cdpr4", joint, 0.12, 0.05);
    int compared = 0, with_slack = 0;
    for (const Vec3& p : core::random_frame_points(robot, 60, 3)) {
      if (p.z() > 4.0) continue;  // keep to the low branch the reference's start reaches
      const core::AllCableResult all = core::solve_all_cables(robot, p, {});
      // No equilibrium above the floor, or one found through it: the reference has no floor.
      if (all.force_residual > core::kForceTolerance || all.status == core::SetStatus::kInaccessible) continue;
      const Eigen::Vector3d ref = reference_equilibrium(reference_of(robot), p);
      INFO(core::to_string(joint) << " at " << p.transpose() << ": " << all.p.transpose() << " vs " << ref.transpose());
      CHECK((all.p - ref).norm() < 1e-6);
      CHECK(all.force_residual <= core::kForceTolerance);
      ++compared;
      with_slack += !all.slack.empty();
    }
    CHECK(compared > 30);
    CHECK(with_slack > 0);  // the comparison covers slack cables, not only four taut ones
  }
}

TEST_CASE("All cables: stiffer cables approach the rigid pulley error as 1 / E", "[core][all_cables]") {
  core::Robot robot = test::make_robot("cdpr3", core::Joint::kDR);
  core::EvaluationOptions rigid;
  rigid.model.elastic = false;
  int compared = 0;
  for (const Vec3& p : core::random_frame_points(robot, 30, 11)) {
    const core::PointResult geometric = core::evaluate_point(robot, p, rigid);
    if (!geometric.feasible() || geometric.chosen().tensions.minCoeff() <= 0.0) continue;
    double gap[2];
    for (int k = 0; k < 2; ++k) {
      robot.cable.young_modulus = k == 0 ? 1e12 : 1e13;
      gap[k] = (core::solve_all_cables(robot, p, {}).p - geometric.chosen().p).norm();
    }
    INFO("at " << p.transpose() << ": " << gap[0] << " m at 1e12 Pa, " << gap[1] << " m at 1e13 Pa");
    CHECK(gap[1] < 0.15 * gap[0]);
    ++compared;
  }
  CHECK(compared > 10);
}

TEST_CASE("All cables: rigid cables and points outside the frame refused", "[core][all_cables]") {
  const core::Robot robot = test::make_robot("cdpr4", core::Joint::kSR);
  core::EvaluationOptions rigid;
  rigid.model.elastic = false;
  CHECK_THROWS_WITH(core::solve_all_cables(robot, Vec3(0, 0, 1), rigid), Contains("needs elastic cables"));
  CHECK_THROWS_AS(core::solve_all_cables(robot, Vec3(9, 0, 1), {}), std::invalid_argument);
  // Under a pulley's vertical the geometry breaks: a status, not a crash.
  const core::AllCableResult under = core::solve_all_cables(robot, Vec3(-2.5, -2.5, 1.0), {});
  CHECK_FALSE(under.feasible());
}
