// A user-defined robot plan: 2^(4-1) on CDPR4 adding the platform mass M, with M = J:h:r_p,
// run through the same engine as the paper's study (RW_max per run, RW_C, global index).
//   ./build/mass_plan_example [OUT_DIR] [POINTS]
#include <fmt/format.h>

#include <iostream>
#include <string>

#include "studies/experiment/robot_experiment.hpp"

int main(int argc, char** argv) {
  using namespace cdpr;
  // The plan: four factors, one generator.
  studies::RobotExperiment experiment{
      doe::FractionalPlan({doe::Factor::categorical("J", {"sr", "dr"}), doe::Factor::numeric("h", {0.100, 0.150}),
                           doe::Factor::numeric("r_p", {0.035, 0.098}), doe::Factor::numeric("M", {200, 400})},
                          {"M=J:h:r_p"}),
      [](const doe::FactorialPlan& plan, std::size_t run) {
        core::Robot robot = core::preset_robot("cdpr4");
        robot.pulley = {core::parse_joint(plan.label(run, 0)), plan.value(run, 1), plan.value(run, 2)};
        robot.platform_mass = plan.value(run, 3);
        return robot;
      },
      {}};
  studies::StudyContext ctx;
  ctx.out_dir = argc > 1 ? argv[1] : "out/mass_plan";
  ctx.log = &std::cout;
  studies::ExperimentSettings settings;
  settings.index.points = argc > 2 ? std::stoul(argv[2]) : 27000;
  const studies::ExperimentResult result = studies::run_robot_experiment(ctx, experiment, settings);
  // The plan is a fraction: print each effect with its alias chain.
  fmt::print("{}, resolution {}\n", experiment.plan.defining_relation_label(), experiment.plan.resolution_label());
  for (std::size_t e = 0; e < result.effects.effects.size(); ++e) {
    fmt::print("{:>10}  {:+8.2f} mm  ({})\n", result.effects.effects[e].label, result.effects.effects[e].value * 1e3,
               experiment.plan.alias_chain_label(experiment.plan.alias_chains()[e]));
  }
}
