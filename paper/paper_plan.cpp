#include "paper/paper_plan.hpp"

#include <fmt/format.h>

#include "paper/paper_values.hpp"

namespace cdpr::paper {

core::Robot with_base_settings(core::Robot preset, const core::Robot& base) {
  preset.cable = base.cable;
  if (base.cable_young_modulus.size() == preset.pulleys.size()) preset.cable_young_modulus = base.cable_young_modulus;
  preset.platform_mass = base.platform_mass;
  preset.gravity = base.gravity;
  if (base.floor) {
    preset.floor = base.floor;
    for (core::Vec3& c : preset.winches) c.z() = base.winches.front().z();
  }
  return preset;
}

core::AxisBox full_run_rw_c() { return {core::Vec3(-2.15, -2.4, 0.0), core::Vec3(2.15, 2.4, 3.9)}; }

core::Robot paper_cdpr4(const core::Robot& base, const core::PulleyDesign& pulley) {
  core::Robot robot = with_base_settings(core::preset_robot("cdpr4"), base);
  robot.pulley = pulley;
  core::validate(robot);
  return robot;
}

studies::RobotExperiment paper_experiment_on(RobotOfPulley robot) {
  const PaperTable& t = table();
  std::vector<doe::Factor> factors = {doe::Factor::categorical("J", {"sr", "dr"}),
                                      doe::Factor::numeric("h", {t.h_low, t.h_high}),
                                      doe::Factor::numeric("r_p", {t.r_p_low, t.r_p_high})};
  studies::RobotExperiment experiment{doe::FractionalPlan(std::move(factors)), {}, {}};
  const doe::FactorialPlan plan = experiment.plan.plan();
  experiment.run_name = [plan](std::size_t run) { return fmt::format("test {}", paper_test_number(plan, run)); };
  experiment.configure = [robot = std::move(robot)](const doe::FactorialPlan& plan, std::size_t run) {
    const core::Joint joint = core::parse_joint(plan.label(run, plan.factor_index("J")));
    return robot({joint, plan.value(run, plan.factor_index("h")), plan.value(run, plan.factor_index("r_p"))});
  };
  return experiment;
}

studies::RobotExperiment paper_experiment(const core::Robot& base) {
  return paper_experiment_on([base](const core::PulleyDesign& pulley) { return paper_cdpr4(base, pulley); });
}

int paper_test_number(const doe::FactorialPlan& plan, std::size_t run) {
  const auto level = [&](const char* factor) {
    return static_cast<int>(plan.level_index(run, plan.factor_index(factor)));
  };
  return 1 + 4 * level("J") + 2 * level("h") + level("r_p");
}

std::vector<std::string> plan_effect_labels() {
  const studies::RobotExperiment experiment = paper_experiment(core::preset_robot("cdpr4"));
  std::vector<std::string> labels;
  for (const auto& chain : experiment.plan.alias_chains()) labels.push_back(experiment.plan.effect_label(chain.words.front().mask));
  return labels;
}

int first_test_of(core::Joint joint) {
  const studies::RobotExperiment experiment = paper_experiment(core::preset_robot("cdpr4"));
  const doe::Factor& factor = experiment.plan.factors().at(experiment.plan.plan().factor_index("J"));
  for (std::size_t level = 0; level < factor.level_count(); ++level) {
    if (factor.label(level) == core::to_string(joint)) return 1 + 4 * static_cast<int>(level);
  }
  throw std::invalid_argument("joint " + core::to_string(joint) + " is not a level of the paper's plan");
}

core::AxisBox plan_rw_c(const studies::StudyContext& ctx, const studies::WorkspaceSettings& rw_max) {
  studies::ExperimentResult plan;
  studies::common_workspace(ctx, paper_experiment(ctx.robot), rw_max, &plan);
  return plan.rw_c;
}

}  // namespace cdpr::paper
