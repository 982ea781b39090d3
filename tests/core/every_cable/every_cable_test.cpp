// The all-cable elastic equilibrium (MODEL.md §8): for three cables it is DEGM_E wherever
// every tension is positive; for four it agrees with an independent implementation (the
// reference geometry, a finite-difference Newton solve of the force balance); stiff cables
// recover the rigid pulley error; bad input refused.
#include <catch2/catch.hpp>

#include <cmath>

#include "core/every_cable/every_cable_equilibrium.hpp"
#include "core/every_cable/every_cable_problem.hpp"
#include "core/robot/random_points.hpp"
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
      const core::EveryCableResult all = core::solve_every_cable(robot, p, options);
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
      const core::EveryCableResult all = core::solve_every_cable(robot, p, {});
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
      gap[k] = (core::solve_every_cable(robot, p, {}).p - geometric.chosen().p).norm();
    }
    INFO("at " << p.transpose() << ": " << gap[0] << " m at 1e12 Pa, " << gap[1] << " m at 1e13 Pa");
    CHECK(gap[1] < 0.15 * gap[0]);
    ++compared;
  }
  CHECK(compared > 10);
}

TEST_CASE("All cables: the analytic Jacobian of the force balance equals the Jets' one", "[core][all_cables]") {
  using Jet = ceres::Jet<double, 3>;
  for (core::Joint joint : {core::Joint::kSR, core::Joint::kDR}) {
    const core::Robot robot = test::make_robot("cdpr4", joint, 0.12, 0.05);
    int compared = 0;
    for (const Vec3& p_des : core::random_frame_points(robot, 40, 5)) {
      const core::EveryCableProblem problem = core::make_every_cable_problem(robot, p_des, false);
      // Below p_des, where three cables are taut (DR paths are centimetres shorter than L0).
      Vec3 p = p_des;
      for (double drop = 0.01; drop < 0.5 && core::taut_cables(problem, p) < 3; drop *= 2.0) p = p_des - Vec3(0.0, 0.0, drop);
      if (core::taut_cables(problem, p) < 3) continue;
      Vec3 r;
      Eigen::Matrix3d J;
      REQUIRE(core::force_balance_with_jacobian(problem, p, &r, &J));
      core::Vec3T<Jet> r_jet;
      const core::Vec3T<Jet> p_jet(Jet(p.x(), 0), Jet(p.y(), 1), Jet(p.z(), 2));
      REQUIRE(core::force_balance<Jet>(problem, p_jet, &r_jet));
      Eigen::Matrix3d J_jet;
      for (int k = 0; k < 3; ++k) {
        CHECK(r[k] == Approx(r_jet[k].a).epsilon(1e-12).margin(1e-9));
        J_jet.row(k) = r_jet[k].v.transpose();
      }
      INFO(core::to_string(joint) << " at " << p.transpose() << ":\n" << J << "\nJets:\n" << J_jet);
      CHECK((J - J_jet).norm() <= 1e-9 * J_jet.norm());
      ++compared;
    }
    CHECK(compared > 20);
  }
}

TEST_CASE("All cables: the energy's gradient is the force balance for SR", "[core][all_cables]") {
  using Jet = ceres::Jet<double, 3>;
  const core::Robot robot = test::make_robot("cdpr4", core::Joint::kSR, 0.12, 0.05);
  const Vec3 p_des(0.4, -0.3, 2.0);
  const core::EveryCableProblem problem = core::make_every_cable_problem(robot, p_des, false);
  for (double drop : {0.0, 0.005, 0.02}) {
    const Vec3 p = p_des - Vec3(0.0, 0.0, drop);
    Jet v;
    REQUIRE(core::potential_energy<Jet>(problem, core::Vec3T<Jet>(Jet(p.x(), 0), Jet(p.y(), 1), Jet(p.z(), 2)), &v));
    Vec3 f;
    REQUIRE(core::force_balance<double>(problem, p, &f));
    INFO("drop " << drop << ": grad V " << v.v.transpose() << ", force balance " << f.transpose());
    CHECK((v.v - f).norm() <= 1e-9 * (1.0 + f.norm()));
  }
}

TEST_CASE("All cables: the three solvers reach the same equilibrium where they converge", "[core][all_cables]") {
  for (core::Joint joint : {core::Joint::kSR, core::Joint::kDR}) {
    const core::Robot robot = test::make_robot("cdpr4", joint, 0.12, 0.05);
    core::EvaluationOptions options;
    options.model.exact_dr = joint == core::Joint::kDR;  // the energy needs exact DR
    int compared = 0, energy_converged = 0;
    for (const Vec3& p : core::random_frame_points(robot, 40, 9)) {
      const core::EveryCableResult lm = core::solve_every_cable(robot, p, options);
      if (!lm.feasible()) continue;
      const core::EveryCableResult jets = core::solve_every_cable(robot, p, options, core::EveryCableMethod::kForceBalanceJets);
      const core::EveryCableResult energy = core::solve_every_cable(robot, p, options, core::EveryCableMethod::kEnergy);
      INFO(core::to_string(joint) << " at " << p.transpose() << ": " << lm.p.transpose() << " / " << jets.p.transpose()
                                  << " / " << energy.p.transpose() << ", energy residual " << energy.force_residual);
      CHECK((lm.p - jets.p).norm() < 1e-9);
      ++compared;
      if (!energy.feasible()) continue;  // the line search stalls above 1e-7 N more often (bench solver)
      ++energy_converged;
      // Hanging from one SR cable, the platform rests under the sheave's tangent point,
      // which turns with the swivel: a circle of equilibria at one height.
      const bool circle = joint == core::Joint::kSR && std::max(lm.slack.size(), energy.slack.size()) >= 3;
      if (circle) {
        CHECK(lm.p.z() == Approx(energy.p.z()).margin(1e-6));
        continue;
      }
      CHECK((lm.p - energy.p).norm() < 1e-6);
      CHECK(lm.slack == energy.slack);
    }
    CHECK(compared > 20);
    CHECK(energy_converged > compared / 2);
  }
  const core::Robot dr = test::make_robot("cdpr4", core::Joint::kDR);
  CHECK_THROWS_WITH(core::solve_every_cable(dr, Vec3(0, 0, 2), {}, core::EveryCableMethod::kEnergy),
                    Contains("only for SR pulleys or exact DR"));
}

TEST_CASE("All cables: rigid cables and points outside the frame refused", "[core][all_cables]") {
  const core::Robot robot = test::make_robot("cdpr4", core::Joint::kSR);
  core::EvaluationOptions rigid;
  rigid.model.elastic = false;
  CHECK_THROWS_WITH(core::solve_every_cable(robot, Vec3(0, 0, 1), rigid), Contains("needs elastic cables"));
  CHECK_THROWS_AS(core::solve_every_cable(robot, Vec3(9, 0, 1), {}), std::invalid_argument);
  // Under a pulley's vertical the geometry breaks: a status, not a crash.
  const core::EveryCableResult under = core::solve_every_cable(robot, Vec3(-2.5, -2.5, 1.0), {});
  CHECK_FALSE(under.feasible());
}
