// The rigid-platform equilibrium (MODEL.md §9) against what must hold: the point-mass limit
// is §8's all-cable equilibrium, an independent implementation (rigid_reference.hpp, the
// potential energy minimised with finite differences) finds the same poses, every converged
// pose balances forces and moments, the analytic Jacobian is the Jets', and E -> infinity
// leaves only the pulleys' geometry.
#include <catch2/catch.hpp>

#include <cmath>

#include "core/every_cable/every_cable_equilibrium.hpp"
#include "core/robot/random_points.hpp"
#include "core/rigid/rigid_equilibrium.hpp"
#include "core/robot/robot_file.hpp"
#include "tests/core/reference_robot.hpp"
#include "tests/core/rigid_reference.hpp"

namespace core = cdpr::core;
namespace rr = cdpr::test::rigid_reference;
using cdpr::test::as_reference_robot;
using Catch::Matchers::Contains;

namespace {

constexpr double kDegreesToRad = M_PI / 180.0;

double draw(std::uint64_t seed, std::uint64_t i, int which) {
  return core::keyed_uniform(seed, i, static_cast<std::uint64_t>(which));
}

// A CoGiRo pose: the reference point anywhere over most of the floor, tilted up to 8 degrees.
std::pair<core::Vec3, core::Mat3> random_cogiro_pose(std::uint64_t i) {
  const core::Vec3 p(-5.5 + 11.0 * draw(11, i, 0), -4.0 + 8.0 * draw(11, i, 1), 0.3 + 3.7 * draw(11, i, 2));
  const core::Vec3 rpy = (i % 3 == 0 ? 0.0 : 8.0 * kDegreesToRad) * core::Vec3(2 * draw(11, i, 3) - 1, 2 * draw(11, i, 4) - 1, 2 * draw(11, i, 5) - 1);
  return {p, core::rotation_from_rpy(rpy)};
}

core::Robot cogiro_with_joint(core::Joint joint) {
  core::Robot robot = core::preset_robot("cogiro");
  if (joint == core::Joint::kNone) robot.pulley = {core::Joint::kNone, 0.0, 0.0};
  return robot;
}

}  // namespace

TEST_CASE("rigid platform: every b_i = 0 and c = 0 is the all-cable equilibrium of §8", "[rigid_platform]") {
  for (core::Joint joint : {core::Joint::kSR, core::Joint::kDR}) {
    core::Robot robot = core::preset_robot("cdpr4");
    robot.pulley = {joint, 0.12, 0.05};
    core::Robot point = robot;
    point.anchors.assign(4, core::Vec3::Zero());
    int compared = 0;
    for (std::uint64_t i = 0; compared < 100 && i < 400; ++i) {
      const core::Vec3 p(-2.2 + 4.4 * draw(3, i, 0), -2.2 + 4.4 * draw(3, i, 1), 0.3 + 4.0 * draw(3, i, 2));
      const core::EveryCableResult all = core::solve_every_cable(robot, p, {});
      const core::RigidResult rigid = core::solve_rigid_platform(point, p, core::Mat3::Identity(), {});
      if (!all.feasible()) continue;
      INFO(core::to_string(joint) << " pose " << p.transpose());
      REQUIRE(rigid.feasible());
      CHECK((rigid.p - all.p).norm() < 1e-9);
      CHECK(rigid.R == core::Mat3::Identity());  // undetermined: reported as R_des
      ++compared;
    }
    CHECK(compared == 100);
  }
}

TEST_CASE("rigid platform: an independent energy minimisation finds the same CoGiRo poses", "[rigid_platform]") {
  for (core::Joint joint : {core::Joint::kSR, core::Joint::kNone}) {
    const core::Robot robot = cogiro_with_joint(joint);
    const rr::Robot reference = as_reference_robot(robot);
    int compared = 0, tilted = 0, with_slack = 0;
    for (std::uint64_t i = 0; compared < 100 && i < 600; ++i) {
      const auto [p_des, R_des] = random_cogiro_pose(i);
      const core::RigidResult r = core::solve_rigid_platform(robot, p_des, R_des, {});
      if (!r.feasible()) continue;
      const rr::Equilibrium e = rr::solve(reference, {p_des, R_des}, {r.p, r.R});  // started at our answer: the same minimum?
      const rr::Equilibrium from_desired = rr::solve(reference, {p_des, R_des});
      INFO(core::to_string(joint) << " pose " << i << ": " << p_des.transpose());
      REQUIRE(from_desired.converged);
      CHECK((from_desired.pose.p - r.p).norm() < 1e-7);
      CHECK(rr::orientation_error(from_desired.pose.R, r.R) < 1e-7);
      CHECK((e.pose.p - r.p).norm() < 1e-7);
      CHECK(r.force_residual <= core::kWrenchTolerance);
      CHECK(r.moment_residual <= core::kWrenchTolerance);
      CHECK(r.min_stiffness_eigenvalue > 0.0);
      tilted += !R_des.isIdentity(0.0);
      with_slack += !r.slack.empty();
      ++compared;
    }
    CHECK(compared == 100);
    CHECK(tilted > 50);
    if (joint == core::Joint::kSR) CHECK(with_slack > 10);  // without pulleys CoGiRo keeps every cable taut here
  }
}

// Near the frame's edges the platform swings far from the desired pose onto fewer cables
// (where Levenberg-Marquardt on |r|^2 from the desired pose stalled, and Newton on the energy
// crosses the slack/taut switches): the poses found are the reference energy's minima.
TEST_CASE("rigid platform: the poses the fallbacks solve are minima of the reference's energy", "[rigid_platform]") {
  const core::Robot robot = core::preset_robot("cogiro");
  const rr::Robot reference = as_reference_robot(robot);
  int swung = 0;
  for (const core::Vec3& p_des : core::random_frame_points(robot, 700, 1)) {
    const core::RigidResult r = core::solve_rigid_platform(robot, p_des, core::Mat3::Identity(), {});
    if (!r.feasible() || r.error < 0.1 || r.slack.size() < 2) continue;
    INFO("pose " << p_des.transpose() << ", error " << r.error << " m");
    const rr::Equilibrium e = rr::solve(reference, {p_des, core::Mat3::Identity()}, {r.p, r.R});
    REQUIRE(e.converged);
    CHECK(e.min_hessian_eigenvalue > 0.0);
    CHECK((e.pose.p - r.p).norm() < 1e-7);
    CHECK(rr::orientation_error(e.pose.R, r.R) < 1e-7);
    ++swung;
  }
  CHECK(swung >= 5);
}

TEST_CASE("rigid platform: the energy's analytic gradient is its Jets' away from w = 0", "[rigid_platform]") {
  using Jet = ceres::Jet<double, 6>;
  for (core::Joint joint : {core::Joint::kSR, core::Joint::kNone}) {
    const core::Robot robot = cogiro_with_joint(joint);
    for (std::uint64_t i = 0; i < 20; ++i) {
      const auto [p_des, R_des] = random_cogiro_pose(i);
      const core::RigidProblem problem = core::make_rigid_problem(robot, p_des, R_des, false);
      const core::Vec3 p = p_des - core::Vec3(0.0, 0.0, 0.01 + 0.02 * draw(7, i, 0));
      const core::Vec3 w = 0.2 * core::Vec3(draw(7, i, 1) - 0.5, draw(7, i, 2) - 0.5, draw(7, i, 3) - 0.5);
      double energy = 0.0;
      core::Vec6 gradient;
      REQUIRE(core::platform_energy_gradient(problem, p, R_des, w, &energy, &gradient));
      Jet vj;
      REQUIRE(core::platform_energy<Jet>(problem, core::Vec3T<Jet>(Jet(p.x(), 0), Jet(p.y(), 1), Jet(p.z(), 2)), R_des,
                                         core::Vec3T<Jet>(Jet(w.x(), 3), Jet(w.y(), 4), Jet(w.z(), 5)), &vj));
      INFO(core::to_string(joint) << " pose " << i);
      CHECK(energy == vj.a);
      CHECK((gradient - vj.v).cwiseAbs().maxCoeff() <= 1e-9 * (1.0 + vj.v.cwiseAbs().maxCoeff()));
    }
  }
}

TEST_CASE("rigid platform: the analytic Jacobian is the Jets' and the methods agree", "[rigid_platform]") {
  const core::Robot robot = core::preset_robot("cogiro");
  for (std::uint64_t i = 0; i < 30; ++i) {
    const auto [p_des, R_des] = random_cogiro_pose(i);
    const core::RigidProblem problem = core::make_rigid_problem(robot, p_des, R_des, false);
    const core::Vec3 p = p_des - core::Vec3(0.0, 0.0, 0.01 + 0.02 * draw(5, i, 0));
    const core::Mat3 R = R_des * core::rotation_exp(0.01 * core::Vec3(draw(5, i, 1), draw(5, i, 2), draw(5, i, 3)));
    core::Vec6 r;
    core::Mat6 J;
    if (!core::platform_wrench_with_jacobian(problem, p, R, &r, &J)) continue;
    using Jet = ceres::Jet<double, 6>;
    const core::Vec3T<Jet> pj(Jet(p.x(), 0), Jet(p.y(), 1), Jet(p.z(), 2));
    const core::Vec3T<Jet> wj(Jet(0.0, 3), Jet(0.0, 4), Jet(0.0, 5));
    core::Vec6T<Jet> rj;
    REQUIRE(core::platform_wrench<Jet>(problem, pj, R, wj, &rj));
    for (int row = 0; row < 6; ++row) {
      CHECK(std::abs(rj[row].a - r[row]) <= 1e-9 * (1.0 + std::abs(r[row])));
      for (int col = 0; col < 6; ++col) CHECK(std::abs(rj[row].v[col] - J(row, col)) <= 1e-9 * (1.0 + J.cwiseAbs().maxCoeff()));
    }
  }
  for (std::uint64_t i = 0; i < 10; ++i) {
    const auto [p_des, R_des] = random_cogiro_pose(i);
    const core::RigidResult a = core::solve_rigid_platform(robot, p_des, R_des, {}, core::RigidJacobian::kAnalytic);
    const core::RigidResult j = core::solve_rigid_platform(robot, p_des, R_des, {}, core::RigidJacobian::kJets);
    const core::RigidResult f = core::solve_rigid_platform(robot, p_des, R_des, {}, core::RigidJacobian::kForwardDifferences);
    CHECK(a.status == j.status);
    CHECK(a.status == f.status);
    if (!a.feasible()) continue;
    CHECK((a.p - j.p).norm() < 1e-9);
    CHECK((a.p - f.p).norm() < 1e-8);
  }
  // The exact DR: its lever arm a fixed point, Jets in place of the analytic Jacobian.
  core::Robot dr = core::preset_robot("cogiro");
  dr.pulley.joint = core::Joint::kDR;
  core::EvaluationOptions exact;
  exact.model.exact_dr = true;
  int exact_feasible = 0;
  for (std::uint64_t i = 0; i < 6; ++i) {
    const auto [p_des, R_des] = random_cogiro_pose(i);
    const core::RigidResult a = core::solve_rigid_platform(dr, p_des, R_des, exact, core::RigidJacobian::kAnalytic);
    const core::RigidResult f = core::solve_rigid_platform(dr, p_des, R_des, exact, core::RigidJacobian::kForwardDifferences);
    CHECK(a.status == f.status);
    if (!a.feasible()) continue;
    CHECK(std::max(a.force_residual, a.moment_residual) <= core::kWrenchTolerance);
    CHECK((a.p - f.p).norm() < 1e-8);
    ++exact_feasible;
  }
  CHECK(exact_feasible >= 4);
}

TEST_CASE("rigid platform: E -> infinity leaves only the pulleys' geometry", "[rigid_platform]") {
  const core::Vec3 p_des(1.0, 0.5, 2.0);
  const core::Mat3 R_des = core::rotation_from_rpy({0.05, -0.03, 0.1});
  core::Robot none = cogiro_with_joint(core::Joint::kNone);
  none.cable.young_modulus *= 1e6;
  const core::RigidResult exact = core::solve_rigid_platform(none, p_des, R_des, {});
  REQUIRE(exact.feasible());
  CHECK(exact.error < 1e-6);  // the standard lengths are exact without pulleys
  CHECK(exact.orientation_error < 1e-6);
  std::vector<core::RigidResult> sr;
  for (double scale : {1.0, 1e4, 1e6}) {
    core::Robot robot = cogiro_with_joint(core::Joint::kSR);
    robot.cable.young_modulus *= scale;
    sr.push_back(core::solve_rigid_platform(robot, p_des, R_des, {}));
    REQUIRE(sr.back().feasible());
  }
  CHECK(sr[2].error > 0.05);  // the SR pulleys lengthen every path: the platform rises by centimetres
  CHECK((sr[1].p - sr[2].p).norm() < 1e-3 * (sr[0].p - sr[2].p).norm());  // the elastic part falls about as 1/E
}

TEST_CASE("rigid platform: bad platforms and orientations refused with the field and the limit", "[rigid_platform]") {
  core::Robot robot = core::preset_robot("cogiro");
  robot.anchors.pop_back();
  CHECK_THROWS_WITH(core::validate(robot), Contains("platform.anchors has 7 anchors for 8 cables"));
  robot = core::preset_robot("cogiro");
  robot.anchors[2].y() = std::nan("");
  CHECK_THROWS_WITH(core::validate(robot), Contains("platform.anchors[3] = (-0.503, nan, 0) has a non-finite coordinate"));
  robot = core::preset_robot("cogiro");
  robot.center_of_mass = core::Vec3(0.0, 0.0, 12.0);
  CHECK_THROWS_WITH(core::validate(robot), Contains("is 12 m from P: it must be within 10 m"));
  robot = core::preset_robot("cogiro");
  CHECK_THROWS_WITH(core::solve_rigid_platform(robot, core::Vec3(0, 0, 2), core::rotation_from_rpy({0, 90 * kDegreesToRad, 0}), {}),
                    Contains("pitch = 90 deg must be strictly between -90 and 90 deg"));
  const std::string both = R"({"name": "x", "pulleys": [[0,0,5],[1,0,5],[0,1,5]], "winches": [[0,0,0],[1,0,0],[0,1,0]],
    "platform_mass": 10, "platform": {"mass": 10, "anchors": [[0,0,0],[0,0,0],[0,0,0]]},
    "cable": {"young_modulus": 1e11, "diameter": 0.004, "max_tension": 5000},
    "pulley": {"joint": "none", "lever_arm": 0, "radius": 0}})";
  CHECK_THROWS_WITH(core::parse_robot_json(both, "both.json"), Contains("give platform_mass (a point mass) or platform"));
}

TEST_CASE("rigid platform: a robot file round-trips its platform and per-cable pulleys", "[rigid_platform]") {
  core::Robot robot = core::preset_robot("cogiro");
  robot.cable_pulleys.assign(8, robot.pulley);
  robot.cable_pulleys[3] = {core::Joint::kDR, 0.15, 0.05};
  const core::Robot again = core::parse_robot_json(core::robot_to_json(robot), "again.json");
  CHECK(again.anchors == robot.anchors);
  CHECK(again.center_of_mass == robot.center_of_mass);
  CHECK(again.pulley_of(3).joint == core::Joint::kDR);
  CHECK(again.pulley_of(3).lever_arm == 0.15);
  CHECK(core::robot_to_json(again) == core::robot_to_json(robot));
}
