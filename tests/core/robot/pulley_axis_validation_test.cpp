// Robot fields of MODEL.md §11 are checked before any work: each axis a unit vector, each
// winch on its axis behind its pulley, a ceiling within the pulleys; the robot file reads and
// writes axes, ceiling and sources.
#include <catch2/catch.hpp>

#include "core/robot/robot_file.hpp"
#include "tests/core/test_robots.hpp"

using namespace cdpr;
using Catch::Matchers::Contains;
using core::Vec3;

namespace {

// CDPR4 with pulley 2's axis tilted 30 degrees about x, its winch 4 m behind it on that axis.
core::Robot tilted_cdpr4() {
  core::Robot robot = core::preset_robot("cdpr4");
  robot.pulley_axes.assign(4, Vec3::UnitZ());
  robot.pulley_axes[1] = Vec3(0.0, -std::sin(M_PI / 6), std::cos(M_PI / 6));
  robot.winches[1] = robot.pulleys[1] - 4.0 * robot.pulley_axes[1];
  robot.floor = 0.0;
  return robot;
}

}  // namespace

TEST_CASE("Robot axes: a tilted axis with its winch on it is valid", "[core][robot][axis]") {
  const core::Robot robot = tilted_cdpr4();
  CHECK_NOTHROW(core::validate(robot));
  CHECK_FALSE(robot.vertical_axes());
  CHECK(core::preset_robot("cdpr4").vertical_axes());
}

TEST_CASE("Robot axes: zero, non-unit and off-axis winches are refused with the cable's number", "[core][robot][axis]") {
  core::Robot zero = tilted_cdpr4();
  zero.pulley_axes[2] = Vec3::Zero();
  CHECK_THROWS_WITH(core::validate(zero), Contains("axes[2]") && Contains("cable 3") && Contains("unit vector"));
  core::Robot longer = tilted_cdpr4();
  longer.pulley_axes[2] = Vec3(0.0, 0.0, 1.001);
  CHECK_THROWS_WITH(core::validate(longer), Contains("length 1.001"));
  core::Robot off = tilted_cdpr4();
  off.winches[1] += Vec3(0.002, 0.0, 0.0);
  CHECK_THROWS_WITH(core::validate(off), Contains("winches[1]") && Contains("m off the swivel axis") && Contains("cable 2"));
  core::Robot in_front = tilted_cdpr4();
  in_front.winches[1] = in_front.pulleys[1] + 1.0 * in_front.pulley_axes[1];
  CHECK_THROWS_WITH(core::validate(in_front), Contains("behind") && Contains("cable 2"));
  core::Robot count = tilted_cdpr4();
  count.pulley_axes.pop_back();
  CHECK_THROWS_WITH(core::validate(count), Contains("3 axes for 4 cables"));
}

TEST_CASE("Robot axes: a ceiling above the highest pulley, or a floor above the ceiling, is refused", "[core][robot]") {
  core::Robot robot = core::preset_robot("cdpr4");
  robot.ceiling = 5.5;
  CHECK_THROWS_WITH(core::validate(robot), Contains("ceiling = 5.5") && Contains("highest pulley, 5"));
  robot.ceiling = 2.0;
  robot.floor = 3.0;
  CHECK_THROWS_WITH(core::validate(robot), Contains("floor = 3") && Contains("below the ceiling, 2"));
}

TEST_CASE("Robot file: axes, ceiling, minimum tension and sources round-trip", "[core][robot_file][axis]") {
  core::Robot robot = tilted_cdpr4();
  robot.ceiling = 4.5;
  robot.cable.min_tension = 20.0;
  robot.sources = {{"pulleys", "a test"}, {"cable", "another"}};
  const core::Robot back = core::parse_robot_json(core::robot_to_json(robot), "tilted.json");
  REQUIRE(back.pulley_axes.size() == 4);
  CHECK(back.pulley_axes[1] == robot.pulley_axes[1]);
  CHECK(back.ceiling == robot.ceiling);
  CHECK(back.cable.min_tension == 20.0);
  CHECK(back.sources.size() == 2);
  CHECK(core::robot_to_json(back) == core::robot_to_json(robot));
}
