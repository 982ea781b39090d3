// Cable length offsets (cables[i].length_offset, an encoder's zero): the unstretched length
// is the command plus the offset in every model; compensation commands around them; robot
// files keep them; bad values are refused.
#include <catch2/catch.hpp>

#include <cmath>

#include "core/every_cable/every_cable_equilibrium.hpp"
#include "core/compensation/three_cable_compensation.hpp"
#include "core/model/parameters.hpp"
#include "core/compensation/every_cable_compensation.hpp"
#include "core/robot/robot_file.hpp"
#include "tests/core/test_robots.hpp"

using namespace cdpr;
using Catch::Matchers::Contains;

namespace {

const std::vector<double> kOffsets = {0.004, -0.007, 0.002, 0.010};

core::Robot with_offsets(core::Robot robot) {
  robot.cable_length_offset = kOffsets;
  return robot;
}

}  // namespace

TEST_CASE("Length offsets: an offset is the same as commanding the standard length plus it", "[core][length_offset]") {
  const core::Robot robot = test::make_robot("cdpr4", core::Joint::kSR);
  const core::Robot offset = with_offsets(robot);
  const core::Vec3 p_des(0.5, -0.3, 1.5);
  core::EvaluationOptions options;
  // The three-cable model: each candidate set, against the same set commanded L_TS + d.
  const core::PointResult r = core::evaluate_point(offset, p_des, options);
  REQUIRE(r.feasible());
  for (const core::SetResult& c : r.candidates) {
    core::Vec3 commanded;
    for (int k = 0; k < 3; ++k) {
      commanded[k] = core::standard_length<double>(robot.pulleys[c.set[k]], robot.winches[c.set[k]], p_des) + kOffsets[c.set[k]];
    }
    const core::SetResult same = core::evaluate_problem(robot, core::make_degm_problem_with_lengths(robot, c.set, commanded, options.model),
                                                        p_des, p_des, options);
    CHECK(same.p == c.p);
  }
  // Every cable.
  std::vector<double> commanded;
  for (int i = 0; i < 4; ++i) commanded.push_back(core::standard_length<double>(robot.pulleys[i], robot.winches[i], p_des) + kOffsets[i]);
  const core::CommandedLengths lengths{commanded, core::Vec3::Zero()};
  const core::EveryCableResult all = core::solve_every_cable(offset, p_des, options);
  const core::EveryCableResult same = core::solve_every_cable(robot, p_des, options, core::EveryCableMethod::kForceBalance, &lengths);
  REQUIRE(all.feasible());
  CHECK((all.p - same.p).norm() <= 1e-12);
  // Longer cables lower the platform: every offset positive moves it down.
  core::Robot longer = robot;
  longer.cable_length_offset.assign(4, 0.01);
  CHECK(core::solve_every_cable(longer, p_des, options).p.z() < core::solve_every_cable(robot, p_des, options).p.z() - 0.005);
}

TEST_CASE("Length offsets: compensation commands around them and reaches p_des", "[core][length_offset][compensation]") {
  const core::Robot robot = with_offsets(test::make_robot("cdpr4", core::Joint::kDR));
  core::EvaluationOptions options;
  options.solver.residual_tolerance = 1e-11;
  const core::Vec3 p_des(-0.4, 0.6, 2.0);
  const core::CompensationResult three = core::compensate_point(robot, p_des, options, core::Vec3(0.0, 0.0, -0.01));
  REQUIRE(three.feasible());
  const auto chosen = static_cast<std::size_t>(three.chosen);
  CHECK(three.reached[chosen].error <= 1e-9);
  // The command is the offset-free robot's less each offset.
  const core::CompensationResult plain = core::compensate_point(test::make_robot("cdpr4", core::Joint::kDR), p_des, options);
  for (int k = 0; k < 3; ++k) {
    const int cable = three.commands[chosen].set[k];
    CHECK(three.commands[chosen].compensated[k] == Approx(plain.commands[chosen].compensated[k] - kOffsets[cable]).margin(1e-12));
  }
  options.model.cables = core::CableModel::kAll;
  const core::EveryCableCompensation every =
      core::compensate_every_cable_point(robot, p_des, core::Mat3::Identity(), options, core::Vec3(0.0, 0.0, -0.01));
  REQUIRE(every.feasible());
  CHECK(every.compensated.error <= 1e-9);
}

TEST_CASE("Length offsets: the registry sets them, robot files keep them, bad values refused", "[core][length_offset]") {
  core::Robot robot = core::preset_robot("cdpr4");
  core::EvaluationOptions options;
  core::Parameter("cables[3].length_offset", 4).apply(0.006, &robot, &options);
  CHECK(robot.cable_length_offset == std::vector<double>{0.0, 0.0, 0.006, 0.0});
  const core::Robot again = core::parse_robot_json(core::robot_to_json(robot), "offsets.json");
  CHECK(again.cable_length_offset == robot.cable_length_offset);
  robot.cable_length_offset = {0.0, 0.0, 1.5, 0.0};
  CHECK_THROWS_WITH(core::validate(robot), Contains("cables[3].length_offset = 1.5 m must be finite and within +-1 m"));
  robot.cable_length_offset = {0.0, std::nan(""), 0.0, 0.0};
  CHECK_THROWS_WITH(core::validate(robot), Contains("cables[2].length_offset"));
  robot.cable_length_offset = {0.0, 0.0};
  CHECK_THROWS_WITH(core::validate(robot), Contains("length_offset_per_cable has 2 values for 4 cables"));
}
