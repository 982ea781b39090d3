// The pose's derivatives with respect to robot parameters by the implicit function theorem
// (core/equilibrium/equilibrium_sensitivity.hpp) against central differences of the solved pose, for the
// three-cable, every-cable and rigid-platform equations; Newton's method on the equations
// recovers the solvers' equilibria.
#include <catch2/catch.hpp>

#include <Eigen/Geometry>
#include <Eigen/LU>
#include <cmath>
#include <string>

#include "core/equilibrium/equilibrium_sensitivity.hpp"
#include "core/three_cable/degm_problem.hpp"
#include "core/model/parameters.hpp"
#include "core/compensation/every_cable_compensation.hpp"
#include "core/rigid/rigid_problem.hpp"
#include "core/rigid/rigid_equilibrium.hpp"
#include "tests/core/test_robots.hpp"

using namespace cdpr;

namespace {

const std::vector<std::string> kParameters = {"pulleys[1].x", "pulleys[2].z", "winches[3].z", "cables[3].length_offset",
                                              "cable.young_modulus[1]", "platform_mass", "pulleys[2].lever_arm"};

struct Case {
  core::Robot robot;
  core::EvaluationOptions options;
  core::EquilibriumEquations equations;
  core::PlatformPose pose;
};

core::Robot varied(const core::Robot& robot, const std::string& name, double delta) {
  core::Robot out = robot;
  core::EvaluationOptions options;
  const core::Parameter p(name, robot.cable_count());
  p.apply(p.value(robot, options) + delta, &out, &options);
  return out;
}

double step_of(const core::Robot& robot, const std::string& name) {
  const core::Parameter p(name, robot.cable_count());
  const double v = p.value(robot, core::EvaluationOptions{});
  return 1e-4 * (p.entry().unit == "m" ? 1.0 : std::abs(v));
}

core::Vec6 rotation_vector(const core::Mat3& R, const core::Mat3& R_other) {
  const Eigen::AngleAxisd a(R.transpose() * R_other);
  core::Vec6 out = core::Vec6::Zero();
  out.tail<3>() = a.angle() * a.axis();
  return out;
}

// The solved pose (and the rotation vector from c.pose.R) on a varied robot, from c.pose.
Eigen::VectorXd solved_pose(const Case& c, const core::Robot& robot) {
  core::PlatformPose pose = c.pose;
  REQUIRE(core::newton_equilibrium(robot, c.options, c.equations, &pose));
  Eigen::VectorXd x(c.equations.unknowns());
  x.head<3>() = pose.p;
  if (x.size() == 6) x.tail<3>() = rotation_vector(c.pose.R, pose.R).tail<3>();
  return x;
}

// `relative`: the tolerance relative to the column (the catenaries' pulls bend with a cable's
// unstretched length on a scale of millimetres: their ∂F/∂θ, extrapolated from two central
// differences, is within a few 1e-6 of the limit).
void check_against_differences(const Case& c, double relative = 1e-6) {
  std::vector<double> steps;
  for (const std::string& name : kParameters) steps.push_back(step_of(c.robot, name));
  const core::RobotVariation vary = [&](int j, double d) { return varied(c.robot, kParameters[static_cast<std::size_t>(j)], d); };
  Eigen::MatrixXd dx;
  REQUIRE(core::pose_derivatives(c.robot, c.options.model, c.equations, c.pose, vary, steps, &dx));
  for (std::size_t j = 0; j < kParameters.size(); ++j) {
    const Eigen::VectorXd plus = solved_pose(c, vary(static_cast<int>(j), steps[j]));
    const Eigen::VectorXd minus = solved_pose(c, vary(static_cast<int>(j), -steps[j]));
    const Eigen::VectorXd differences = (plus - minus) / (2.0 * steps[j]);
    const Eigen::VectorXd ift = dx.col(static_cast<Eigen::Index>(j));
    INFO(kParameters[j] << ": IFT " << ift.transpose() << ", differences " << differences.transpose());
    // Relative to the column; a parameter of a slack or inactive cable has none, hence the
    // floor (1e-10 of a unit response per typical size of the parameter).
    CHECK((ift - differences).norm() <= relative * differences.norm() + 1e-14 / steps[j]);
  }
}

}  // namespace

TEST_CASE("Equilibrium sensitivity: three-cable set, IFT against central differences of the solve", "[core][calibration]") {
  Case c{test::make_robot("cdpr4", core::Joint::kSR), {}, {}, {}};
  const core::Vec3 p_des(0.5, -0.3, 1.5);
  const core::PointResult r = core::evaluate_point(c.robot, p_des, c.options);
  REQUIRE(r.feasible());
  c.equations = {core::EquilibriumKind::kThreeCables, r.chosen().set, core::standard_lengths(c.robot, p_des, core::Mat3::Identity()),
                 p_des, core::Mat3::Identity()};
  c.pose.p = r.chosen().p;
  // Newton on the equations keeps the solver's root (to its tolerance).
  core::PlatformPose polished = c.pose;
  REQUIRE(core::newton_equilibrium(c.robot, c.options, c.equations, &polished));
  CHECK((polished.p - c.pose.p).norm() < 1e-8);
  c.pose = polished;
  check_against_differences(c);
}

TEST_CASE("Equilibrium sensitivity: every cable, SR and DR", "[core][calibration]") {
  for (const core::Joint joint : {core::Joint::kSR, core::Joint::kDR}) {
    Case c{test::make_robot("cdpr4", joint), {}, {}, {}};
    c.options.model.cables = core::CableModel::kAll;
    const core::Vec3 p_des(-0.4, 0.6, 2.0);
    const std::vector<double> L = core::standard_lengths(c.robot, p_des, core::Mat3::Identity());
    const core::RigidResult r = core::solve_with_every_cable(c.robot, p_des, core::Mat3::Identity(), c.options, nullptr);
    REQUIRE(r.feasible());
    c.equations = {core::EquilibriumKind::kEveryCable, {}, L, p_des, core::Mat3::Identity()};
    c.pose.p = r.p;
    REQUIRE(core::newton_equilibrium(c.robot, c.options, c.equations, &c.pose));
    CHECK((c.pose.p - r.p).norm() < 1e-8);
    check_against_differences(c);
  }
}

TEST_CASE("Equilibrium sensitivity: CoGiRo's rigid platform, position and rotation", "[core][calibration]") {
  Case c{core::preset_robot("cogiro"), {}, {}, {}};
  const core::Vec3 p_des(0.5, -1.0, 2.0);
  const core::Mat3 R_des = core::rotation_from_rpy(core::Vec3(0.05, -0.03, 0.1));
  c.options.model.orientation = core::Vec3(0.05, -0.03, 0.1);
  const core::RigidResult r = core::solve_rigid_platform(c.robot, p_des, R_des, c.options);
  REQUIRE(r.feasible());
  c.equations = {core::EquilibriumKind::kRigidPlatform, {}, core::standard_lengths(c.robot, p_des, R_des), p_des, R_des};
  c.pose = {r.p, r.R};
  REQUIRE(core::newton_equilibrium(c.robot, c.options, c.equations, &c.pose));
  CHECK((c.pose.p - r.p).norm() < 1e-8);
  check_against_differences(c);
}

TEST_CASE("Equilibrium sensitivity: catenary cables, every kind, the catenary solvers' equilibrium and IFT", "[core][calibration]") {
  // The equations of sagging cables are the catenaries' balance (N), not the straight model's:
  // Newton on them keeps the catenary solvers' equilibrium, which is millimetres from the straight one.
  struct Kind {
    core::Robot robot;
    core::EquilibriumKind kind;
    core::Vec3 p_des;
  };
  const std::vector<Kind> kinds = {{test::make_robot("cdpr4", core::Joint::kSR), core::EquilibriumKind::kThreeCables, {0.5, -0.3, 1.5}},
                                   {test::make_robot("cdpr4", core::Joint::kDR), core::EquilibriumKind::kEveryCable, {-0.4, 0.6, 2.0}},
                                   {core::preset_robot("cogiro"), core::EquilibriumKind::kRigidPlatform, {-2.4, -2.6, 2.8}}};
  for (const Kind& k : kinds) {
    Case c{k.robot, {}, {}, {}};
    c.robot.cable.linear_mass = 0.3;
    c.options.model.cable_shape = core::CableShape::kCatenary;
    if (k.kind == core::EquilibriumKind::kEveryCable) c.options.model.cables = core::CableModel::kAll;
    const std::vector<double> L = core::standard_lengths(c.robot, k.p_des, core::Mat3::Identity());
    c.equations = {k.kind, {}, L, k.p_des, core::Mat3::Identity()};
    core::Vec3 straight_p, catenary_p;
    if (k.kind == core::EquilibriumKind::kThreeCables) {
      const core::PointResult r = core::evaluate_point(c.robot, k.p_des, c.options);
      REQUIRE(r.feasible());
      c.equations.set = r.chosen().set;
      catenary_p = r.chosen().p;
      core::EvaluationOptions straight = c.options;
      straight.model.cable_shape = core::CableShape::kStraight;
      const core::DegmProblem problem = core::make_degm_problem(c.robot, r.chosen().set, k.p_des, straight.model);
      straight_p = core::evaluate_problem(c.robot, problem, k.p_des, k.p_des, straight).p;
    } else {
      const core::RigidResult r = core::solve_with_every_cable(c.robot, k.p_des, core::Mat3::Identity(), c.options, nullptr);
      REQUIRE(r.feasible());
      catenary_p = r.p;
      c.pose.R = r.R;
      core::EvaluationOptions straight = c.options;
      straight.model.cable_shape = core::CableShape::kStraight;
      straight_p = core::solve_with_every_cable(c.robot, k.p_des, core::Mat3::Identity(), straight, nullptr).p;
    }
    INFO("kind " << static_cast<int>(k.kind) << ": catenary " << catenary_p.transpose() << ", straight " << straight_p.transpose());
    REQUIRE((catenary_p - straight_p).norm() > 2e-5);  // the sag moves the platform: the test can tell the two apart
    c.pose.p = catenary_p;
    REQUIRE(core::newton_equilibrium(c.robot, c.options, c.equations, &c.pose));
    CHECK((c.pose.p - catenary_p).norm() < 1e-8);
    check_against_differences(c, 1e-5);
  }
}
