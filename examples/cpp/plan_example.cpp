// A 2^(4-1) plan on a robot of your own (four cables on a 6 m x 4 m x 3 m frame), with a
// response of your own: the largest pose error over five poses of your task.
#include <cdpr/core/three_cable/point_evaluation.hpp>
#include <cdpr/doe/effects.hpp>
#include <cdpr/doe/fractional_plan.hpp>
#include <cdpr/doe/lenth.hpp>
#include <algorithm>
#include <cmath>
#include <cstdio>

using namespace cdpr;

int main() {
  const doe::FractionalPlan plan({doe::Factor::categorical("J", {"sr", "dr"}), doe::Factor::numeric("h", {0.10, 0.15}),
                                  doe::Factor::numeric("r_p", {0.035, 0.098}), doe::Factor::numeric("M", {50, 150})},
                                 {"M=J:h:r_p"});
  const std::vector<core::Vec3> task{{0, 0, 1}, {1.5, 1, 1.5}, {-1.5, 1, 1}, {1.5, -1, 2}, {-1, -1, 0.5}};
  const doe::FactorialPlan& runs = plan.plan();  // each run's levels
  Eigen::VectorXd worst(plan.run_count());
  for (std::size_t run = 0; run < plan.run_count(); ++run) {
    core::Robot robot;
    robot.name = "my_robot";
    robot.pulleys = {{-3, -2, 3}, {3, -2, 3}, {3, 2, 3}, {-3, 2, 3}};
    robot.winches = {{-3, -2, 0}, {3, -2, 0}, {3, 2, 0}, {-3, 2, 0}};
    robot.pulley = {core::parse_joint(runs.label(run, 0)), runs.value(run, 1), runs.value(run, 2)};
    robot.platform_mass = runs.value(run, 3);
    core::validate(robot);
    double& w = worst[static_cast<Eigen::Index>(run)] = 0.0;
    for (const core::Vec3& p : task) {  // an infeasible pose makes the run NaN, never dropped
      const core::PointResult point = core::evaluate_point(robot, p, {});
      w = point.feasible() ? std::max(w, point.chosen().error) : NAN;
    }
  }
  const doe::EffectTable effects = doe::yates_effects(plan, worst);
  const doe::LenthResult lenth = doe::lenth_analysis(effects.values());
  std::printf("%s, resolution %s, largest error over the task: mean %.3f mm\n", plan.defining_relation_label().c_str(),
              plan.resolution_label().c_str(), effects.grand_mean * 1e3);
  for (std::size_t e = 0; e < effects.effects.size(); ++e) {
    std::printf("%-8s %+9.3f mm%s\n", effects.effects[e].label.c_str(), effects.effects[e].value * 1e3,
                std::abs(effects.effects[e].value) > lenth.me ? "  > ME" : "");
  }
}
