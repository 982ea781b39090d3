#pragma once
// Checking a plan's expectations (studies/plan/plan_expectation.hpp): against the design
// before any run, and against the results after them.

#include <string>
#include <vector>

#include "studies/plan/plan_expectation.hpp"
#include "studies/plan/plan_run.hpp"

namespace cdpr::studies {

/// Refuses, before any run, an expectation the plan cannot check: a response, factor or
/// effect it does not have, an effect the design cannot estimate (aliased with another, or
/// of a design without effects), a test the design has no numbers for (Lenth without
/// effects, an ANOVA of a design that has none), Sobol' bounds of another design, runs
/// expected best that the design does not have.
/// @throws std::invalid_argument "WHERE: expect: ..." naming the value and what the plan has.
void validate_expectations(const Plan& plan);

/// Every expectation of result.plan checked on the results, in the plan's order.
std::vector<ExpectationOutcome> check_expectations(const PlanResult& result);

/// The canonical label of an effect written with the plan's factor names in any order
/// ("r_p:J" -> "J:r_p"). @throws std::invalid_argument for a name that is no factor.
std::string canonical_effect(const Plan& plan, const std::string& effect);

}  // namespace cdpr::studies
