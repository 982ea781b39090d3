// Parameter::value (core/model/parameter_values.cpp): every numeric robot parameter of the registry
// reads back what its setter wrote, and writing the value read changes nothing.
#include <catch2/catch.hpp>

#include "core/model/parameters.hpp"
#include "core/robot/frame.hpp"

using namespace cdpr;
using Catch::Matchers::Contains;

namespace {

// The same robot to the model, however stored (a per-cable setter splits the shared design).
bool same_model(const core::Robot& a, const core::Robot& b) {
  bool same = a.pulleys == b.pulleys && a.winches == b.winches && a.platform_mass == b.platform_mass && a.gravity == b.gravity &&
              a.cable.diameter == b.cable.diameter && a.cable.max_tension == b.cable.max_tension &&
              a.center_of_mass == b.center_of_mass && core::Frame(a).floor() == core::Frame(b).floor();
  for (int i = 0; i < a.cable_count(); ++i) {
    const core::PulleyDesign &p = a.pulley_of(i), &q = b.pulley_of(i);
    same = same && p.joint == q.joint && p.lever_arm == q.lever_arm && p.radius == q.radius &&
           a.young_modulus(i) == b.young_modulus(i) && a.length_offset(i) == b.length_offset(i) && a.anchor(i) == b.anchor(i);
  }
  return same;
}

}  // namespace

TEST_CASE("Parameter values: read back what the setters write", "[core][parameters]") {
  for (const char* preset : {"cdpr4", "cogiro"}) {
    const core::Robot robot = core::preset_robot(preset);
    for (const core::ParameterEntry& e : core::parameter_registry()) {
      if (e.categorical() || e.pattern == "frame.scale") continue;
      const std::string name = e.indexed() ? e.pattern.substr(0, e.pattern.find("[i]")) + "[2]" + e.pattern.substr(e.pattern.find("[i]") + 3)
                                           : e.pattern;
      INFO(preset << " " << name);
      const core::Parameter p(name, robot.cable_count());
      core::Robot same = robot;
      core::EvaluationOptions options;
      const double v = p.value(same, options);
      p.apply(v, &same, &options);
      CHECK(same_model(same, robot));
      const double moved = v + (v == 0.0 ? 0.01 : 0.01 * std::abs(v));
      p.apply(moved, &same, &options);
      CHECK(p.value(same, options) == moved);
    }
  }
}

TEST_CASE("Parameter values: no single value is refused with the per-cable name", "[core][parameters]") {
  core::Robot robot = core::preset_robot("cdpr4");
  robot.cable_young_modulus = {1e11, 1e11, 1.1e11, 1e11};
  const core::EvaluationOptions options;
  CHECK_THROWS_WITH(core::Parameter("cable.young_modulus", 4).value(robot, options), Contains("use cable.young_modulus[i]"));
  CHECK_THROWS_WITH(core::Parameter("frame.scale", 4).value(robot, options), Contains("a factor"));
  CHECK_THROWS_WITH(core::Parameter("pulley.joint", 4).value(robot, options), Contains("labels"));
  CHECK(core::Parameter("cable.young_modulus[3]", 4).value(robot, options) == 1.1e11);
}
