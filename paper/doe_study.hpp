#pragma once
// §4.1-4.2, Table 2, Fig. 15-16: the paper's plan run on robots (RW_max per test, RW_C,
// global index per test, effects).

#include <map>
#include <string>
#include <vector>

#include "studies/experiment/robot_experiment.hpp"

namespace cdpr::paper {

/// One test of Table 2.
struct PlanTest {
  int test = 0;  ///< 1..8
  std::size_t run = 0;  ///< standard order
  core::Robot robot;
  double index = 0.0;  ///< m (measured.index, or rebuilt by flip_effect)
  studies::GlobalIndex measured;
  core::AxisBox rw_max;
};

struct DoeResult {
  explicit DoeResult(studies::RobotExperiment plan) : experiment(std::move(plan)) {}
  studies::RobotExperiment experiment;
  studies::ExperimentResult runs;  ///< standard order, with the effects
  std::vector<PlanTest> tests;     ///< Table 2 order
  std::map<std::string, double> effects;  ///< by label ("J:r_p"), m
  double grand_mean = 0.0;
  int smallest_rw_max_test = 0;   ///< the first test of smallest RW_max volume

  const PlanTest& test(int number) const { return tests.at(static_cast<std::size_t>(number - 1)); }
};

/// Runs the plan (validated first). @throws std::invalid_argument as run_robot_experiment.
DoeResult run_paper_doe(const studies::StudyContext& ctx, const studies::ExperimentSettings& settings);

/// Negates one effect and rebuilds the tests' indices from the effects (`cdpr check
/// --flip-effect`: shows the checks that depend on it fail).
/// @throws std::invalid_argument for a label that is not an effect of the plan.
void flip_effect(const std::string& label, DoeResult* result);

}  // namespace cdpr::paper
