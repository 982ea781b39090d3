#pragma once
// The responses of one run of a plan, measured on its robot.

#include <optional>
#include <vector>

#include "studies/plan/plan.hpp"
#include "studies/study_context.hpp"
#include "studies/workspace/workspace_study.hpp"

namespace cdpr::studies {

/// What the responses of every run share: RW_C, when one needs it.
struct PlanDomain {
  std::optional<core::AxisBox> rw_c;
};

/// The values of every response of `plan` for the run whose robot is ctx.robot (in the order
/// of the responses and their value_names()), NaN where a response has no feasible point.
/// `workspace` is the run's RW_max search (for rw_max_volume), `tag` names its stages.
struct ResponseValues {
  std::vector<double> values;
  std::vector<double> errors;     ///< each value's estimated error (global indices), else NaN
  std::size_t index_solves = 0;   ///< desired poses the global indices evaluated
};
/// `factors` holds the run's value of every factor (NaN for a categorical one), for the
/// expressions; ctx.robot is unused when the plan needs no robot.
ResponseValues measure_responses(const StudyContext& ctx, const Plan& plan, const PlanDomain& domain,
                                 const Workspace& workspace, const std::string& tag, const std::vector<double>& factors);

/// Checks every expression: it may use the numeric factors and the values of the responses
/// listed before it. @throws std::invalid_argument naming the response and muParser's message.
void validate_expressions(const Plan& plan);

/// @throws std::invalid_argument when a response's region, poses or path lie outside the
///         robot's frame, or its grid exceeds the memory budget (not the expressions).
void validate_responses(const StudyContext& ctx, const Plan& plan);

}  // namespace cdpr::studies
