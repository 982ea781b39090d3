#include "paper/doe_study.hpp"

#include <fmt/format.h>
#include <fmt/ranges.h>

#include <algorithm>

#include "paper/paper_plan.hpp"

namespace cdpr::paper {

DoeResult run_paper_doe(const studies::StudyContext& ctx, const studies::ExperimentSettings& settings) {
  DoeResult out(paper_experiment(ctx.robot));
  out.runs = studies::run_robot_experiment(ctx, out.experiment, settings);
  const doe::FactorialPlan& plan = out.experiment.plan.plan();
  for (std::size_t run = 0; run < out.runs.runs.size(); ++run) {
    const studies::RunResult& r = out.runs.runs[run];
    out.tests.push_back({paper_test_number(plan, run), run, r.robot, r.index.index, r.index, *r.rw_max});
  }
  std::sort(out.tests.begin(), out.tests.end(), [](const PlanTest& a, const PlanTest& b) { return a.test < b.test; });
  for (const doe::EffectEstimate& e : out.runs.effects.effects) out.effects[e.label] = e.value;
  out.grand_mean = out.runs.effects.grand_mean;
  const PlanTest* smallest = &out.tests.front();
  for (const PlanTest& t : out.tests) {
    if (t.rw_max.volume() < smallest->rw_max.volume()) smallest = &t;
  }
  out.smallest_rw_max_test = smallest->test;
  return out;
}

void flip_effect(const std::string& label, DoeResult* result) {
  if (!result->effects.count(label)) {
    std::vector<std::string> labels;
    for (const auto& entry : result->effects) labels.push_back(entry.first);
    throw std::invalid_argument(fmt::format("--flip-effect \"{}\" is not an effect of the plan (one of {})", label,
                                            fmt::join(labels, ", ")));
  }
  result->effects[label] = -result->effects[label];
  // y = mean + sum over effects of (coded sign of the effect's word) * effect / 2.
  const Eigen::MatrixXd coded = result->experiment.plan.plan().coded();
  for (PlanTest& t : result->tests) {
    double y = result->grand_mean;
    for (const doe::EffectEstimate& e : result->runs.effects.effects) {
      double sign = 1.0;
      for (std::size_t f = 0; f < result->experiment.plan.factor_count(); ++f) {
        if (e.mask & (doe::EffectMask{1} << f)) sign *= coded(static_cast<Eigen::Index>(t.run), static_cast<Eigen::Index>(f));
      }
      y += 0.5 * sign * result->effects.at(e.label);
    }
    t.index = y;
  }
}

}  // namespace cdpr::paper
