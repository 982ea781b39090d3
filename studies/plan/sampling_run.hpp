#pragma once
// Plans of a sampling design (sobol, morris, lhs): factor values drawn from their
// distributions at the design's unit-cube points, runs measured in batches (each batch a
// stage of the cache, so that thousands of runs resume cheaply), and every response value
// analysed: Sobol' indices with bootstrap intervals, or Morris mu* and sigma, and its
// distribution over the runs.

#include <optional>

#include <Eigen/Core>

#include "sensitivity/morris.hpp"
#include "sensitivity/sobol_indices.hpp"
#include "studies/plan/plan_run.hpp"

namespace cdpr::studies {

/// Runs a batch stage holds.
constexpr std::size_t kSamplingBatchRuns = 256;

/// The unit-cube points of a sampling design, one row per run, and what analyses them.
struct SamplingDesign {
  Eigen::MatrixXd unit;
  std::optional<sensitivity::SaltelliDesign> saltelli;
  std::optional<sensitivity::MorrisDesign> morris;
};

/// @pre plan.design.sampling(). @throws std::invalid_argument for a design its factors cannot have.
SamplingDesign sampling_design(const Plan& plan);

/// Checks a sampling plan before any run: no region "rw_c" (it would need every run's
/// RW_max), the design's size, and every factor's distribution applied to the robot at its
/// bounds and median. @throws std::invalid_argument naming the factor, the value and the limit.
void validate_sampling_plan(const Plan& plan, const core::Robot& base);

/// Runs a validated sampling plan.
PlanResult run_sampling_plan(const StudyContext& ctx, const Plan& plan);

}  // namespace cdpr::studies
