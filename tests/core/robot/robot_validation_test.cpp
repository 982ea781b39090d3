// Bad robots, files and points are rejected with a message naming the value and the limit.
#include <catch2/catch.hpp>

#include "core/three_cable/point_evaluation.hpp"
#include "core/robot/robot_file.hpp"
#include "tests/core/test_robots.hpp"

using namespace cdpr;
using Catch::Matchers::Contains;
using core::Vec3;

namespace {

std::string valid_file() {
  return R"({ "name": "box", "pulleys": [[-2,-2,4],[2,-2,4],[2,2,4],[-2,2,4]],
              "winches": [[-2,-2,0],[2,-2,0],[2,2,0],[-2,2,0]], "platform_mass": 200,
              "cable": { "young_modulus": 100e9, "diameter": 0.004, "max_tension": 5000 },
              "pulley": { "joint": "dr", "lever_arm": 0.12, "radius": 0.05 } })";
}

std::string replaced(std::string text, const std::string& from, const std::string& to) {
  const auto at = text.find(from);
  REQUIRE(at != std::string::npos);
  return text.replace(at, from.size(), to);
}

}  // namespace

TEST_CASE("Robot file: a valid file parses and round-trips", "[core][robot_file]") {
  const core::Robot robot = core::parse_robot_json(valid_file(), "box.json");
  CHECK(robot.cable_count() == 4);
  CHECK(robot.pulley.joint == core::Joint::kDR);
  CHECK(robot.gravity == 9.81);
  const core::Robot again = core::parse_robot_json(core::robot_to_json(robot), "again");
  CHECK(again.pulleys == robot.pulleys);
  CHECK(again.pulley.radius == robot.pulley.radius);
}

TEST_CASE("Robot file: bad input is rejected clearly", "[core][robot_file]") {
  auto parse = [](const std::string& text) { return core::parse_robot_json(text, "bad.json"); };
  REQUIRE_THROWS_WITH(parse("{ not json"), Contains("bad.json: malformed JSON"));
  // A number beyond a double is a malformed file too, not a crash (found by fuzz_robot_file).
  REQUIRE_THROWS_WITH(parse("{\"platform_mass\": 1e999}"), Contains("bad.json: malformed JSON"));
  REQUIRE_THROWS_WITH(parse("[1, 2]"), Contains("must hold a JSON object"));
  REQUIRE_THROWS_WITH(parse(replaced(valid_file(), "\"lever_arm\": 0.12", "\"lever_arm\": 0.03")),
                      Contains("lever arm h = 0.03 m must be at least the radius r_p = 0.05 m"));
  REQUIRE_THROWS_WITH(parse(replaced(valid_file(), "\"radius\": 0.05", "\"radius\": 0")),
                      Contains("pulley.radius r_p = 0 must be finite and > 0"));
  REQUIRE_THROWS_WITH(parse(replaced(valid_file(), "100e9", "-5")),
                      Contains("cable.young_modulus = -5 must be finite and > 0"));
  REQUIRE_THROWS_WITH(parse(replaced(valid_file(), "[2,2,0]", "[2,2,5]")),
                      Contains("winches[2] z = 5 m must be below pulleys[2] z = 4 m"));
  REQUIRE_THROWS_WITH(parse(replaced(valid_file(), "[2,2,0]", "[2.5,2,0]")),
                      Contains("off the vertical through pulleys[2]"));
  REQUIRE_THROWS_WITH(parse(replaced(valid_file(), ",[-2,2,0]]", "]")),
                      Contains("has 4 pulleys but 3 winches"));
  REQUIRE_THROWS_WITH(parse(replaced(replaced(valid_file(), "[2,-2,4],[2,2,4],[-2,2,4]]", "[2,-2,4]]"),
                                     "[2,-2,0],[2,2,0],[-2,2,0]]", "[2,-2,0]]")),
                      Contains("has 2 cables; at least 3 are needed"));
  REQUIRE_THROWS_WITH(parse(replaced(valid_file(), "\"dr\"", "\"ball\"")),
                      Contains("joint \"ball\" is not one of none, sr, dr"));
  REQUIRE_THROWS_WITH(parse(replaced(valid_file(), "\"platform_mass\": 200", "\"platfrom_mass\": 200")),
                      Contains("unknown key \"platfrom_mass\""));
  REQUIRE_THROWS_WITH(parse(replaced(valid_file(), "\"platform_mass\": 200,", "")),
                      Contains("missing required key \"platform_mass\""));
  REQUIRE_THROWS_WITH(parse(replaced(valid_file(), "200", "\"heavy\"")),
                      Contains("platform_mass must be a number"));
  REQUIRE_THROWS_WITH(core::load_robot_file("/nonexistent/robot.json"),
                      Contains("cannot read robot file \"/nonexistent/robot.json\""));
}

TEST_CASE("Points: NaN and out-of-frame poses are rejected", "[core][frame]") {
  const core::Robot robot = test::make_robot("cdpr4", core::Joint::kSR);
  REQUIRE_THROWS_WITH(core::evaluate_point(robot, Vec3(NAN, 0, 1), {}),
                      Contains("non-finite coordinate"));
  REQUIRE_THROWS_WITH(core::evaluate_point(robot, Vec3(0, 0, 5.5), {}),
                      Contains("z = 5.5 m is outside the frame") && Contains("[0, 5] m"));
  REQUIRE_THROWS_WITH(core::evaluate_point(robot, Vec3(3, 0, 1), {}),
                      Contains("(3, 0) m is outside the top view"));
  const core::Robot triangle = test::make_robot("cdpr3", core::Joint::kSR);
  // Inside CDPR4's square but outside CDPR3's triangle.
  REQUIRE_THROWS_WITH(core::evaluate_point(triangle, Vec3(2.0, 2.0, 1), {}),
                      Contains("outside the top view"));
  CHECK(core::envelope_volume(triangle) == Approx(54.13).margin(0.005));
  CHECK(core::envelope_volume(robot) == Approx(125.0));
}

TEST_CASE("Presets and joints: unknown names are rejected", "[core][robot]") {
  REQUIRE_THROWS_WITH(core::preset_robot("cdpr5"), Contains("unknown robot preset \"cdpr5\""));
  REQUIRE_THROWS_WITH(core::parse_joint("rr"), Contains("joint \"rr\""));
  CHECK(core::parse_joint("SR") == core::Joint::kSR);
  core::Robot robot = test::make_robot("cdpr4", core::Joint::kNone);
  robot.pulley.lever_arm = 0.1;
  REQUIRE_THROWS_WITH(core::validate(robot), Contains("joint none models fixed exit points"));
}
