// The pretensioned controller (MODEL.md §11): with joint none the standard model is the true
// model and the platform lands exactly at the desired pose, under the planned tensions; with
// pulleys the error left is the pulleys' alone; where no tensions exist the pose says so.
#include <catch2/catch.hpp>

#include <fstream>
#include <sstream>

#include "core/equilibrium/equilibrium_model.hpp"
#include "core/robot/caspr_import.hpp"
#include "tests/core/test_robots.hpp"

using namespace cdpr;
using core::Vec3;

namespace {

core::Robot ipanema2(core::Joint joint) {
  core::CasprImportOptions options;
  options.pulley = joint == core::Joint::kNone ? core::PulleyDesign{joint, 0.0, 0.0} : core::PulleyDesign{joint, 0.1, 0.0665};
  const std::string dir = std::string(CDPR_SOURCE_DIR) + "/examples/caspr/";
  return core::import_caspr_files(dir + "IPAnema_2_bodies.xml", dir + "IPAnema_2_cables.xml", options);
}

core::EvaluationOptions pretensioned(double min_tension) {
  core::EvaluationOptions o;
  o.model.controller = core::Controller::kPretensioned;
  o.model.min_tension = min_tension;
  return o;
}

}  // namespace

TEST_CASE("Pretensioned controller: without pulleys the platform lands at the desired pose", "[core][controller]") {
  const core::EquilibriumModel model(ipanema2(core::Joint::kNone), pretensioned(20.0));
  for (const Vec3& p : {Vec3(0.0, 0.0, 3.0), Vec3(1.0, -0.5, 2.5), Vec3(-1.5, 1.0, 2.0)}) {
    core::Command command(p);
    command.start_offset = Vec3(0.02, -0.01, -0.03);  // found by the solver, not given to it
    const core::Equilibrium e = model.solve(command);
    CAPTURE(p.transpose());
    REQUIRE(e.feasible());
    CHECK(e.iterations > 0);
    CHECK(e.error < 1e-9);
    CHECK(e.orientation_error < 1e-9);
    for (const double t : e.tensions) {
      CHECK(t >= 20.0 - 1e-6);
      CHECK(t <= 200.0);
    }
  }
}

TEST_CASE("Pretensioned controller: the standard controller leaves a stiff fully constrained robot off its pose",
          "[core][controller]") {
  core::EvaluationOptions standard;
  const core::EquilibriumModel model(ipanema2(core::Joint::kNone), standard);
  const core::Equilibrium e = model.solve(core::Command(Vec3(0.0, 0.0, 3.0)));
  // No pretension: the platform sinks until the upper cables stretch under its weight, the
  // lower ones slack.
  CHECK(e.p.z() < 3.0);
  CHECK_FALSE(e.slack.empty());
}

TEST_CASE("Pretensioned controller: with SR pulleys the error is the pulleys' alone", "[core][controller]") {
  const core::EquilibriumModel with(ipanema2(core::Joint::kSR), pretensioned(20.0));
  const core::Equilibrium e = with.solve(core::Command(Vec3(0.0, 0.0, 3.0)));
  // No slack absorbs the pulleys' length error: the platform is pulled centimetres away, and
  // the stiff cables far beyond their 200 N.
  CHECK(e.residual < 1e-6);
  CHECK(e.error > 0.01);
  CHECK(e.status == core::SetStatus::kOverTension);
  const std::optional<std::vector<double>> lengths = with.controller_lengths(Vec3(0.0, 0.0, 3.0), core::Mat3::Identity());
  REQUIRE(lengths);
  CHECK(e.commanded == *lengths);
}

TEST_CASE("Pretensioned controller: where no tensions within the limits exist, the pose says so", "[core][controller]") {
  // CDPR4's point mass on every cable cannot have every cable pull 5000 N and hold 300 kg.
  core::EvaluationOptions o = pretensioned(5000.0);
  o.model.cables = core::CableModel::kAll;
  const core::EquilibriumModel model(test::make_robot("cdpr4", core::Joint::kNone), o);
  const core::Equilibrium e = model.solve(core::Command(Vec3(0.5, 0.5, 2.0)));
  CHECK(e.status == core::SetStatus::kNoTensions);
  CHECK_FALSE(e.feasible());
  CHECK_FALSE(model.controller_lengths(Vec3(0.5, 0.5, 2.0), core::Mat3::Identity()));
}

TEST_CASE("Pretensioned controller: the three-cable model is refused, as it holds the platform by three cables",
          "[core][controller]") {
  const core::Robot robot = test::make_robot("cdpr4", core::Joint::kNone);
  CHECK_THROWS_WITH(core::EquilibriumModel(robot, pretensioned(0.0)),
                    Catch::Contains("--controller pretensioned") && Catch::Contains("--cables all"));
  core::EvaluationOptions all = pretensioned(0.0);
  all.model.cables = core::CableModel::kAll;
  const core::EquilibriumModel model(robot, all);
  core::Command command(Vec3(0.5, 0.5, 2.0));
  command.start_offset = Vec3(0.0, 0.0, 0.05);
  const core::Equilibrium e = model.solve(command);
  REQUIRE(e.feasible());
  CHECK(e.error < 1e-9);  // every cable's planned tension holds the point mass at p_des
}

TEST_CASE("Pretensioned controller: an encoder's offset is not the controller's to know", "[core][controller]") {
  core::Robot robot = ipanema2(core::Joint::kNone);
  robot.cable_length_offset.assign(8, 0.0);
  robot.cable_length_offset[0] = 0.005;  // cable 1 pays out 5 mm more than commanded
  const core::EquilibriumModel model(robot, pretensioned(20.0));
  const core::Equilibrium e = model.solve(core::Command(Vec3(0.0, 0.0, 3.0)));
  CHECK(e.error > 1e-3);  // the platform moves, as under the standard controller: calibration sees it
  const core::EquilibriumModel exact(ipanema2(core::Joint::kNone), pretensioned(20.0));
  CHECK(e.commanded == exact.solve(core::Command(Vec3(0.0, 0.0, 3.0))).commanded);
}
