#pragma once
// The responses of a plan: checked against its robot, measured at one run, and the key of
// what their values depend on.

#include <optional>
#include <string>
#include <vector>

#include "studies/plan/plan.hpp"
#include "studies/plan/responses/response_context.hpp"
#include "studies/study_context.hpp"
#include "studies/workspace/workspace_study.hpp"

namespace cdpr::studies {

/// The values of every response of `plan` for the run whose robot is ctx.robot (in the order
/// of the responses and their value_names()), NaN where a response has no feasible point.
/// `workspace` is the run's RW_max search (for rw_max_volume), `tag` names its stages.
/// `factors` holds the run's value of every factor (NaN for a categorical one), for the
/// expressions; ctx.robot is unused when the plan needs no robot.
ResponseValues measure_responses(const StudyContext& ctx, const Plan& plan, const PlanDomain& domain,
                                 const Workspace& workspace, const std::string& tag, const std::vector<double>& factors);

/// Checks every response against ctx.robot (the plan's): its region, poses or path inside
/// the frame, its grid within the memory budget, its expression using only the numeric
/// factors and the responses listed before it.
/// @throws std::invalid_argument naming the response.
void validate_responses(const StudyContext& ctx, const Plan& plan);

/// What a run's stage depends on besides its robot: every field of every response, the
/// RW_max search and the region RW_C (when known). Derived from the responses' to_json, so
/// that a setting cannot be left out of it.
std::string responses_key(const Plan& plan, const std::optional<core::AxisBox>& rw_c);

}  // namespace cdpr::studies
