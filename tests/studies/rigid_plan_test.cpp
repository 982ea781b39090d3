// Plans on a rigid platform: the orientation error as a response (of = "orientation"), equal
// to the equilibrium solved directly at the run's robot, and refused for a point mass.
#include <catch2/catch.hpp>

#include <cmath>

#include "core/rigid/rigid_equilibrium.hpp"
#include "studies/plan/plan_file.hpp"
#include "studies/plan/plan_run.hpp"
#include "tests/temp_dir.hpp"

using namespace cdpr;
using Catch::Matchers::Contains;

namespace {

const char* kRigidPlan = R"(name = "tilt"
robot = "cogiro"
[rw_max]
spacing = 1.0
[design]
type = "full"
[[factor]]
name = "J"
parameter = "pulley.joint"
levels = ["sr", "dr"]
[[factor]]
name = "yaw"
parameter = "orientation.yaw"
levels = [0.0, 0.1]
[[response]]
name = "position"
kind = "errors_at"
points = [[0.0, 0.0, 2.0], [2.0, -1.5, 1.5]]
[[response]]
name = "tilt"
kind = "errors_at"
of = "orientation"
points = [[0.0, 0.0, 2.0], [2.0, -1.5, 1.5]]
[[response]]
name = "mean_tilt"
kind = "global_index"
of = "orientation"
region = { min = [-2.0, -2.0, 1.0], max = [2.0, 2.0, 3.0] }
points = 27
)";

studies::StudyContext cogiro_context(const std::string& out) {
  studies::StudyContext ctx;
  ctx.robot = core::preset_robot("cogiro");
  ctx.out_dir = out;
  return ctx;
}

}  // namespace

TEST_CASE("Plan files on a rigid platform: the orientation error is the equilibrium's", "[studies][plan][rigid_platform]") {
  const test::TempDir dir;
  const studies::Plan plan = studies::parse_plan(kRigidPlan, "tilt.toml");
  const studies::PlanResult result = studies::run_plan(cogiro_context(dir.path().string()), plan);
  REQUIRE(result.runs.size() == 4);
  const std::vector<core::Vec3> poses = {core::Vec3(0.0, 0.0, 2.0), core::Vec3(2.0, -1.5, 1.5)};
  for (const studies::PlanRun& run : result.runs) {
    for (std::size_t i = 0; i < poses.size(); ++i) {
      const core::RigidResult r =
          core::solve_rigid_platform(run.robot, poses[i], core::rotation_from_rpy(run.options.model.orientation), run.options);
      REQUIRE(r.feasible());
      CHECK(run.values[i] == r.error);
      CHECK(run.values[2 + i] == r.orientation_error);
    }
    CHECK(run.values[4] > 0.0);    // a mean over the box's feasible nodes, rad
    CHECK(run.values[4] < 0.05);
  }
}

TEST_CASE("Plan files: the orientation error of a point mass is refused", "[studies][plan][rigid_platform]") {
  std::string text = kRigidPlan;
  text.replace(text.find("cogiro"), 6, "cdpr4");
  const studies::Plan plan = studies::parse_plan(text, "tilt.toml");
  studies::StudyContext ctx = cogiro_context("/nonexistent");
  ctx.robot = core::preset_robot("cdpr4");
  CHECK_THROWS_WITH(studies::validate_plan(ctx, plan),
                    Contains("response \"tilt\": of = \"orientation\" needs a rigid platform; robot \"cdpr4\" is a point mass"));
  std::string wrong = kRigidPlan;
  wrong.replace(wrong.find("of = \"orientation\""), 18, "of = \"angle\"");
  CHECK_THROWS_WITH(studies::parse_plan(wrong, "tilt.toml"), Contains("error measure \"angle\" is not one of position, orientation"));
}
