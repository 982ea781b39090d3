// The cable laws (core/cable/cable_law.hpp, MODEL.md §10): the polynomial law against its own
// formula, its derivative, energy and inverse; the refusal of a law that stops increasing
// below T_a; the analytic Jacobians of every model with a stiffening law against Jets; each
// model's equilibrium obeying the law; a stiffer rope letting the platform drop less.
#include <catch2/catch.hpp>

#include <ceres/jet.h>

#include <cmath>
#include <nlohmann/json.hpp>
#include <string>

#include "core/every_cable/every_cable_equilibrium.hpp"
#include "core/every_cable/every_cable_problem.hpp"
#include "core/cable/cable_law.hpp"
#include "core/three_cable/degm_problem.hpp"
#include "core/model/parameters.hpp"
#include "core/rigid/rigid_equilibrium.hpp"
#include "core/rigid/rigid_problem.hpp"
#include "core/robot/robot_file.hpp"
#include "tests/core/test_robots.hpp"

using namespace cdpr;

namespace {

// MODEL.md §10's illustrative fibre (E1 = 60 GPa, E2 = 1.5e12 Pa) with a cubic term as well.
constexpr double kE1 = 60e9, kE2 = 1.5e12, kE3 = 5e13;

core::Robot fibre_robot(const std::string& preset, core::Joint joint) {
  core::Robot robot = preset == "cogiro" ? core::preset_robot("cogiro") : test::make_robot(preset, joint);
  robot.cable.young_modulus = kE1;
  robot.cable_young_modulus.clear();
  robot.cable.law_e2 = kE2;
  robot.cable.law_e3 = kE3;
  core::validate(robot);
  return robot;
}

// MODEL.md §10 written out, independently of the code under test.
double polynomial_tension(const core::Robot& robot, double strain) {
  return robot.cable.area() * (kE1 * strain + kE2 * strain * strain + kE3 * strain * strain * strain);
}

double relative(double a, double b) { return std::abs(a - b) / std::max(std::abs(b), 1e-300); }

}  // namespace

TEST_CASE("Cable law: the polynomial law, its tangent, energy and inverse", "[core][cable_law]") {
  const core::Robot robot = fibre_robot("cdpr4", core::Joint::kSR);
  const core::CableLaw law = robot.cable_law(0);
  REQUIRE(law.stiffens());
  for (const double strain : {1e-6, 1e-4, 2e-3, 1e-2, 3e-2}) {
    INFO("strain " << strain);
    const double t = law.tension(strain);
    CHECK(relative(t, polynomial_tension(robot, strain)) < 1e-14);
    const double h = 1e-6 * strain;
    CHECK(relative(law.tangent(strain), (law.tension(strain + h) - law.tension(strain - h)) / (2 * h)) < 1e-7);
    CHECK(relative(law.strain(t), strain) < 1e-13);
    // The inverse's derivative through a Jet tension: 1 / (dt/dε).
    const ceres::Jet<double, 1> jet_strain = law.strain(ceres::Jet<double, 1>(t, 0));
    CHECK(relative(jet_strain.v[0], 1.0 / law.tangent(strain)) < 1e-12);
    CHECK(relative(law.strain_slope(t), 1.0 / law.tangent(strain)) < 1e-12);
    // The same law in the stretch of a 7.3 m cable.
    const double L0 = 7.3, s = strain * L0;
    const core::StretchLaw stretch = law.at_length(L0);
    CHECK(relative(stretch.tension(s), t) < 1e-13);
    CHECK(relative(stretch.secant(s) * s, stretch.tension(s)) < 1e-14);
    const double hs = 1e-6 * s;
    const double tangent = (stretch.tension(s + hs) - stretch.tension(s - hs)) / (2 * hs);
    CHECK(relative(stretch.tangent(s), tangent) < 1e-7);
    CHECK(relative(stretch.secant(s) + stretch.tangent_excess(s), stretch.tangent(s)) < 1e-14);
    CHECK(relative((stretch.energy(s + hs) - stretch.energy(s - hs)) / (2 * hs), stretch.tension(s)) < 1e-7);
  }
  // MODEL.md §10: at ε = 1 % the illustrative fibre (E3 = 0) is 1.5 times as stiff as at rest.
  core::Robot illustrative = robot;
  illustrative.cable.law_e3 = 0.0;
  const core::CableLaw fibre = illustrative.cable_law(0);
  CHECK(fibre.tangent(0.01) / fibre.tangent(0.0) == Approx(1.5).epsilon(1e-12));
}

TEST_CASE("Cable law: E2 = E3 = 0 evaluates t = E S eps itself", "[core][cable_law]") {
  // The linear law's results are the paper's bit for bit because its expressions are those of
  // t = E S eps, in the same order: compared here with ==, not with a tolerance.
  const core::Robot robot = test::make_robot("cdpr4", core::Joint::kSR);
  const core::CableLaw law = robot.cable_law(2);
  CHECK_FALSE(law.stiffens());
  const double ES = robot.axial_stiffness(2), L0 = 9.87654321, s = 0.0123456;
  CHECK(law.strain(1234.5) == 1234.5 * (1.0 / ES));
  CHECK(law.strain_slope(1234.5) == 1.0 / ES);
  const core::StretchLaw stretch = law.at_length(L0);
  CHECK(stretch.tension(s) == (ES / L0) * s);
  CHECK(stretch.energy(s) == 0.5 * (ES / L0) * s * s);
  CHECK(stretch.secant(s) == ES / L0);
  CHECK(stretch.tangent_excess(s) == 0.0);
  // Rigid cables: nothing stretches.
  CHECK(robot.cable_law(0, false).strain(5000.0) == 0.0);
}

TEST_CASE("Cable law: a law that stops increasing below T_a is refused with its numbers", "[core][cable_law]") {
  core::Robot robot = test::make_robot("cdpr4", core::Joint::kSR);
  // E1 + 2 E2 ε = 0 at ε = 102.2e9 / 2e13 = 0.00511, where t = 3281 N < T_a = 5140 N.
  robot.cable.law_e2 = -1e13;
  REQUIRE_THROWS_WITH(core::validate(robot), Catch::Contains("cable 1") && Catch::Contains("stops increasing") &&
                                                 Catch::Contains("e = 0.00511") && Catch::Contains("T_a = 5140 N"));
  // The same softening, turning only above T_a (ε = 0.0511, t = 32.8 kN): accepted.
  robot.cable.law_e2 = -1e12;
  CHECK_NOTHROW(core::validate(robot));
  // A cubic that turns down (E3 < 0) below T_a, and a non-finite modulus.
  robot.cable.law_e2 = 0.0;
  robot.cable.law_e3 = -1e16;
  CHECK_THROWS_WITH(core::validate(robot), Catch::Contains("stops increasing"));
  robot.cable.law_e3 = std::nan("");
  CHECK_THROWS_WITH(core::validate(robot), Catch::Contains("cable.law_e2 = 0 Pa and cable.law_e3 = nan Pa must be finite"));
  // From a robot file, and through the registry.
  core::Robot good = fibre_robot("cdpr4", core::Joint::kDR);
  const core::Robot back = core::parse_robot_json(core::robot_to_json(good), "round trip");
  CHECK(back.cable.law_e2 == kE2);
  CHECK(back.cable.law_e3 == kE3);
  nlohmann::json doc = nlohmann::json::parse(core::robot_to_json(good));
  doc["cable"]["law_e2"] = -1e13;
  CHECK_THROWS_WITH(core::parse_robot_json(doc.dump(), "bad.json"), Catch::Contains("stops increasing"));
  core::EvaluationOptions options;
  const core::Parameter e2("cable.law_e2", good.cable_count());
  e2.apply(2e12, &good, &options);
  CHECK(e2.value(good, options) == 2e12);
}

TEST_CASE("Cable law: the analytic Jacobians of a stiffening law are the Jets'", "[core][cable_law]") {
  using Jet3 = ceres::Jet<double, 3>;
  using Jet6 = ceres::Jet<double, 6>;
  for (const core::Joint joint : {core::Joint::kSR, core::Joint::kDR}) {
    const core::Robot robot = fibre_robot("cdpr4", joint);
    const core::Vec3 p_des(0.4, -0.6, 1.8), p(0.41, -0.58, 1.7);  // below p_des: every cable taut
    const core::EveryCableProblem every = core::make_every_cable_problem(robot, p_des, false);
    core::Vec3 residual;
    Eigen::Matrix3d analytic;
    REQUIRE(core::force_balance_with_jacobian(every, p, &residual, &analytic));
    core::Vec3T<Jet3> x, force;
    for (int k = 0; k < 3; ++k) x[k] = Jet3(p[k], k);
    REQUIRE(core::force_balance<Jet3>(every, x, &force));
    REQUIRE(core::taut_cables(every, p) == 4);
    for (int k = 0; k < 3; ++k) {
      CHECK((analytic.row(k) - force[k].v.transpose()).norm() <= 1e-9 * analytic.norm());
      CHECK(std::abs(residual[k] - force[k].a) <= 1e-9 * std::abs(robot.external_force().z()));
    }
    const core::DegmProblem three = core::make_degm_problem(robot, {0, 1, 2}, p_des, core::ModelOptions{});
    const core::DegmState<double> state = core::evaluate_degm<double>(three, p);
    REQUIRE(state.valid);
    const Eigen::Matrix3d J = core::degm_jacobian(three, p, state);
    const core::DegmState<Jet3> jets = core::evaluate_degm<Jet3>(three, x);
    for (int k = 0; k < 3; ++k) CHECK((J.row(k) - jets.residual[k].v.transpose()).norm() <= 1e-9 * J.norm());
  }
  const core::Robot cogiro = fibre_robot("cogiro", core::Joint::kSR);
  const core::Vec3 p_des(0.5, -1.0, 2.0), p(0.52, -1.01, 1.9);
  const core::Mat3 R = core::rotation_from_rpy(core::Vec3(0.02, -0.01, 0.03));
  const core::RigidProblem rigid = core::make_rigid_problem(cogiro, p_des, core::Mat3::Identity(), false);
  core::Vec6 wrench;
  core::Mat6 analytic;
  REQUIRE(core::platform_wrench_with_jacobian(rigid, p, R, &wrench, &analytic));
  core::Vec3T<Jet6> pj, w;
  for (int k = 0; k < 3; ++k) {
    pj[k] = Jet6(p[k], k);
    w[k] = Jet6(0.0, k + 3);
  }
  Eigen::Matrix<Jet6, 6, 1> jets;
  REQUIRE(core::platform_wrench<Jet6>(rigid, pj, R, w, &jets));
  for (int k = 0; k < 6; ++k) CHECK((analytic.row(k) - jets[k].v.transpose()).norm() <= 1e-9 * analytic.norm());
}

TEST_CASE("Cable law: every model's equilibrium obeys the polynomial law, and a stiffer rope drops less", "[core][cable_law]") {
  const core::Robot fibre = fibre_robot("cdpr4", core::Joint::kSR);
  core::Robot linear = fibre;
  linear.cable.law_e2 = linear.cable.law_e3 = 0.0;
  const core::Vec3 p_des(0.5, -0.3, 1.5);
  core::EvaluationOptions options;
  // The paper's three-cable model: at the solved pose each active cable's path is
  // L0 (1 + ε) with t(ε) the statics' tension.
  const core::PointResult three = core::evaluate_point(fibre, p_des, options);
  REQUIRE(three.feasible());
  const core::SetResult& chosen = three.chosen();
  const core::DegmProblem problem = core::make_degm_problem(fibre, chosen.set, p_des, options.model);
  const core::DegmState<double> state = core::evaluate_degm<double>(problem, chosen.p);
  for (int k = 0; k < 3; ++k) {
    const double strain = state.cables[k].L_TE / problem.unstretched_length[k] - 1.0;
    CHECK(std::abs(polynomial_tension(fibre, strain) - state.tensions[k]) < 1e-3);
  }
  CHECK(chosen.p.z() > core::evaluate_point(linear, p_des, options).chosen().p.z());
  // Every cable of a point mass: t_i = t(ε_i) and the forces balance the weight.
  const core::EveryCableResult every = core::solve_every_cable(fibre, p_des, options);
  REQUIRE(every.feasible());
  const core::EveryCableProblem all = core::make_every_cable_problem(fibre, p_des, false);
  core::Vec3 balance = -fibre.external_force();
  for (int i = 0; i < fibre.cable_count(); ++i) {
    const auto k = static_cast<std::size_t>(i);
    const core::CableGeometry<double> g = core::cable_geometry<double, core::GeometryOutputs::kLengths>(
        fibre.pulleys[k], fibre.winches[k], fibre.pulley_of(i), every.p);
    const double strain = std::max(0.0, g.L_TE / all.L0[k] - 1.0);
    CHECK(std::abs(polynomial_tension(fibre, strain) - every.tensions[k]) < 1e-3);
    balance += every.tensions[k] * g.u_E;
  }
  CHECK(balance.norm() < 1e-6);
  CHECK(every.p.z() > core::solve_every_cable(linear, p_des, options).p.z());
  // A rigid platform (CoGiRo's 8 cables).
  const core::Robot cogiro = fibre_robot("cogiro", core::Joint::kSR);
  const core::RigidResult rigid = core::solve_rigid_platform(cogiro, core::Vec3(0.5, -1.0, 2.0), core::Mat3::Identity(), options);
  REQUIRE(rigid.feasible());
  const core::RigidProblem rp = core::make_rigid_problem(cogiro, core::Vec3(0.5, -1.0, 2.0), core::Mat3::Identity(), false);
  for (int i = 0; i < cogiro.cable_count(); ++i) {
    const auto k = static_cast<std::size_t>(i);
    const core::CableGeometry<double> g = core::cable_geometry<double, core::GeometryOutputs::kLengths>(
        cogiro.pulleys[k], cogiro.winches[k], cogiro.pulley_of(i), core::attachment(cogiro, i, rigid.p, rigid.R));
    CHECK(std::abs(polynomial_tension(cogiro, std::max(0.0, g.L_TE / rp.L0[k] - 1.0)) - rigid.tensions[k]) < 1e-3);
  }
  CHECK(rigid.force_residual < 1e-6);
  CHECK(rigid.moment_residual < 1e-6);
}
