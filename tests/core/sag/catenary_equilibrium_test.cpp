// The platform's equilibria with sagging cables (core/three_cable/catenary_set.hpp,
// core/rigid/rigid_catenary.hpp): weightless they are the straight model's (three-cable sets, every
// cable, rigid platforms; the exact DR too), with weight their force residual is within 1e-7 N and an
// independent sum of the catenaries' end forces balances the weight.
#include <catch2/catch.hpp>

#include <cmath>

#include "core/every_cable/every_cable_equilibrium.hpp"
#include "core/three_cable/catenary_set.hpp"
#include "core/robot/random_points.hpp"
#include "core/rigid/rigid_equilibrium.hpp"
#include "core/robot/robot_file.hpp"
#include "core/sag/sagging_cable.hpp"

using namespace cdpr;

namespace {

core::EvaluationOptions catenary_options() {
  core::EvaluationOptions options;
  options.model.cable_shape = core::CableShape::kCatenary;
  return options;
}

core::Robot with_joint(core::Joint joint) {
  core::Robot robot = core::preset_robot("cdpr4");
  robot.pulley.joint = joint;
  return robot;
}

// The catenaries' forces on a point mass at p, summed afresh from core/sagging_cable, plus
// the weight: zero at an equilibrium.
core::Vec3 net_force(const core::Robot& robot, const std::vector<int>& cables, const std::vector<double>& L0,
                     const core::Vec3& p) {
  core::Vec3 net = robot.external_force();
  for (std::size_t k = 0; k < cables.size(); ++k) {
    const core::SaggingCable c = core::sagging_cable(robot, cables[k], p, L0[k], robot.cable_weight_per_length());
    REQUIRE(c.status == core::CatenaryStatus::kConverged);
    net += c.force_on_platform;
  }
  return net;
}

}  // namespace

TEST_CASE("Catenary sets: weightless they are the straight model's three-cable equilibria", "[catenary]") {
  for (const core::Joint joint : {core::Joint::kSR, core::Joint::kDR, core::Joint::kNone}) {
    for (const double mass : {0.0, 1e-9}) {
      core::Robot robot = with_joint(joint);
      robot.cable.linear_mass = mass;
      int compared = 0;
      for (const core::Vec3& p : core::random_frame_points(robot, 60, 7)) {
        const core::PointResult straight = core::evaluate_point(robot, p, core::EvaluationOptions{});
        const core::PointResult catenary = core::evaluate_point(robot, p, catenary_options());
        REQUIRE(straight.candidates.size() == catenary.candidates.size());
        for (std::size_t k = 0; k < straight.candidates.size(); ++k) {
          const core::SetResult& s = straight.candidates[k];
          if (!s.feasible() || s.pushing()) continue;  // a pushing cable has no catenary
          const core::SetResult& c = catenary.candidates[k];
          REQUIRE(c.feasible());
          CHECK((c.p - s.p).norm() < 1e-9);
          CHECK((c.tensions - s.tensions).norm() < 1e-6 * s.tensions.norm());
          ++compared;
        }
      }
      CHECK(compared >= 100);
    }
  }
}

TEST_CASE("Catenary, exact DR: weightless it is the straight exact-DR equilibrium, sets and every cable", "[catenary]") {
  core::Robot robot = with_joint(core::Joint::kDR);
  robot.cable.linear_mass = 1e-9;
  core::EvaluationOptions straight, catenary = catenary_options();
  straight.model.exact_dr = catenary.model.exact_dr = true;
  int sets = 0, every = 0;
  for (const core::Vec3& p : core::random_frame_points(robot, 60, 9)) {
    const core::PointResult s = core::evaluate_point(robot, p, straight), c = core::evaluate_point(robot, p, catenary);
    REQUIRE(s.candidates.size() == c.candidates.size());
    for (std::size_t k = 0; k < s.candidates.size(); ++k) {
      if (!s.candidates[k].feasible() || s.candidates[k].pushing()) continue;
      REQUIRE(c.candidates[k].feasible());
      CHECK((c.candidates[k].p - s.candidates[k].p).norm() < 1e-9);
      ++sets;
    }
    core::EvaluationOptions all_straight = straight, all_catenary = catenary;
    all_straight.model.cables = all_catenary.model.cables = core::CableModel::kAll;
    const core::EveryCableResult a = core::solve_every_cable(robot, p, all_straight);
    if (!a.feasible()) continue;
    const core::EveryCableResult b = core::solve_every_cable(robot, p, all_catenary);
    REQUIRE(b.feasible());
    CHECK((b.p - a.p).norm() < 1e-9);
    ++every;
  }
  CHECK(sets >= 100);
  CHECK(every >= 50);
}

TEST_CASE("Catenary, every cable: weightless it is the straight all-cable equilibrium", "[catenary]") {
  for (const core::Joint joint : {core::Joint::kSR, core::Joint::kDR, core::Joint::kNone}) {
    core::EvaluationOptions all = catenary_options(), straight;
    all.model.cables = straight.model.cables = core::CableModel::kAll;
    const core::Robot robot = with_joint(joint);
    int compared = 0, slack = 0;
    for (const core::Vec3& p : core::random_frame_points(robot, 120, 8)) {
      const core::EveryCableResult s = core::solve_every_cable(robot, p, straight);
      if (!s.feasible()) continue;
      const core::EveryCableResult c = core::solve_every_cable(robot, p, all);
      REQUIRE(c.feasible());
      CHECK((c.p - s.p).norm() < 1e-9);
      CHECK(c.slack == s.slack);
      slack += !s.slack.empty();
      ++compared;
    }
    CHECK(compared >= 100);
    CHECK(slack > 0);  // slack cables are among the cases
  }
  // At a corner, within h + r_p of pulley 4's axis, three cables slack (cdpr bench solver's
  // seeded points found it): the cable leaves the sheave's inner side.
  const core::Robot robot = core::preset_robot("cdpr4");
  core::EvaluationOptions all = catenary_options(), straight;
  all.model.cables = straight.model.cables = core::CableModel::kAll;
  const core::Vec3 corner(-2.3711, 2.42432, 3.30402);
  const core::EveryCableResult s = core::solve_every_cable(robot, corner, straight);
  const core::EveryCableResult c = core::solve_every_cable(robot, corner, all);
  REQUIRE(s.feasible());
  REQUIRE(c.feasible());
  CHECK((c.p - s.p).norm() < 1e-9);
}

TEST_CASE("Catenary equilibria with 4 mm steel: the catenaries' forces balance the weight", "[catenary]") {
  for (const core::Joint joint : {core::Joint::kSR, core::Joint::kDR}) {
  core::Robot robot = with_joint(joint);
  robot.cable.linear_mass = 0.0625;
  core::EvaluationOptions all = catenary_options();
  all.model.cables = core::CableModel::kAll;
  int converged = 0;
  double largest_move = 0.0;
  for (const core::Vec3& p : core::random_frame_points(robot, 40, 9)) {
    const core::EveryCableResult straight = core::solve_every_cable(robot, p, core::EvaluationOptions{});
    const core::EveryCableResult c = core::solve_every_cable(robot, p, all);
    if (!c.feasible()) continue;
    ++converged;
    CHECK(c.force_residual <= 1e-7);
    std::vector<int> taut;
    std::vector<double> L0;
    const std::vector<double> commanded = core::standard_lengths(robot, p, core::Mat3::Identity());
    for (int i = 0; i < robot.cable_count(); ++i) {
      if (std::find(c.slack.begin(), c.slack.end(), i) != c.slack.end()) continue;
      taut.push_back(i);
      L0.push_back(commanded[static_cast<std::size_t>(i)]);
    }
    CHECK(net_force(robot, taut, L0, c.p).norm() <= 1e-7);
    if (straight.feasible()) largest_move = std::max(largest_move, (c.p - straight.p).norm());
  }
  CHECK(converged >= 30);
  CHECK(largest_move > 1e-6);  // the weight moves the platform
  }
}

TEST_CASE("Catenary, rigid platform: weightless it is the straight equilibrium of CoGiRo", "[catenary]") {
  const core::Robot robot = core::preset_robot("cogiro");
  int compared = 0;
  for (const core::Vec3& p : core::random_frame_points(robot, 110, 10)) {
    const core::Vec3 rpy(0.04 * std::sin(p.x()), 0.03 * std::cos(p.y()), 0.05 * std::sin(p.z()));
    const core::Mat3 R = core::rotation_from_rpy(rpy);
    const core::RigidResult s = core::solve_rigid_platform(robot, p, R, core::EvaluationOptions{});
    if (!s.feasible()) continue;
    const core::RigidResult c = core::solve_rigid_platform(robot, p, R, catenary_options());
    REQUIRE(c.feasible());
    CHECK((c.p - s.p).norm() < 1e-9);
    CHECK(core::orientation_error(s.R, c.R) < 1e-9);
    ++compared;
  }
  CHECK(compared >= 100);
}

TEST_CASE("Catenary, rigid platform with CoGiRo's cable: the wrench balances", "[catenary]") {
  for (const bool exact_dr : {false, true}) {  // its SR pulleys; DR ones on the exact universal joint
    core::Robot robot = core::preset_robot("cogiro");
    robot.cable.linear_mass = 0.141;
    if (exact_dr) robot.pulley.joint = core::Joint::kDR;
    core::EvaluationOptions options = catenary_options();
    options.model.exact_dr = exact_dr;
    int converged = 0;
    for (const core::Vec3& p : core::random_frame_points(robot, 30, 11)) {
      const core::RigidResult c = core::solve_rigid_platform(robot, p, core::Mat3::Identity(), options);
      if (!c.feasible()) continue;
      ++converged;
      CHECK(c.force_residual <= 1e-7);
      CHECK(c.moment_residual <= 1e-7);
    }
    CHECK(converged >= 20);
  }
}

TEST_CASE("Catenary: bad input is refused or gets a status", "[catenary]") {
  core::Robot robot = core::preset_robot("cdpr4");
  for (const double bad : {-0.1, std::nan("")}) {
    robot.cable.linear_mass = bad;
    CHECK_THROWS_WITH(core::validate(robot), Catch::Contains("cable.linear_mass") && Catch::Contains(">= 0"));
    CHECK_THROWS_WITH(core::evaluate_point(robot, core::Vec3(0, 0, 2), catenary_options()),
                      Catch::Contains("cable.linear_mass"));
  }
  robot.cable.linear_mass = 0.0625;
  core::EvaluationOptions desired = catenary_options();
  desired.model.tension_check = core::TensionCheck::kDesiredPose;
  CHECK_THROWS_WITH(core::evaluate_point(robot, core::Vec3(0, 0, 2), desired), Catch::Contains("--tension-at solved"));
  core::EvaluationOptions rigid = catenary_options();
  rigid.model.elastic = false;
  CHECK_THROWS_WITH(core::evaluate_point(robot, core::Vec3(0, 0, 2), rigid), Catch::Contains("elastic"));
  // A cable far too short to reach: a status (stretched beyond T_a, or no catenary), never a
  // crash or a hang.
  robot.pulley.joint = core::Joint::kSR;
  for (const double L0 : {0.5, 1e-3}) {
    const core::SaggingCable c = core::sagging_cable(robot, 0, core::Vec3(1.0, 1.0, 1.0), L0, 0.0625 * 9.81);
    const bool converged = c.status == core::CatenaryStatus::kConverged;
    if (converged) CHECK(c.tension_at_sheave > robot.cable.max_tension);
  }
  for (const double L0 : {0.0, -1.0, std::nan("")}) {
    CHECK_THROWS_WITH(core::sagging_cable(robot, 0, core::Vec3(1.0, 1.0, 1.0), L0, 0.0625 * 9.81),
                      Catch::Contains("unstretched length") && Catch::Contains("> 0"));
  }
  // On a pulley's swivel axis there is no pulley plane: a status, not a NaN force.
  const core::Vec3 under_pulley = robot.pulleys[0] - core::Vec3(0.0, 0.0, 2.0);
  CHECK(core::sagging_cable(robot, 0, under_pulley, 9.0, 0.0625 * 9.81).status == core::CatenaryStatus::kNotConverged);
  core::EvaluationOptions all = catenary_options();
  all.model.cables = core::CableModel::kAll;
  const core::EveryCableResult corner = core::solve_every_cable(robot, under_pulley, all);
  CHECK((!corner.feasible() || std::isfinite(corner.force_residual)));
  CHECK(std::isfinite(corner.p.norm()));
  const std::vector<double> short_commands(4, 1.0);
  const core::PointResult point = core::evaluate_point_with_lengths(robot, core::Vec3(0, 0, 2), short_commands, catenary_options());
  CHECK_FALSE(point.feasible());
}
