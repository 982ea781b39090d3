#pragma once
// The analysis of one response value of a plan's runs.

#include "studies/plan/plan_run.hpp"

namespace cdpr::studies {

/// Effects (Yates for a regular two-level design, main effects for a screening design) with
/// Lenth's PSE, ME and SME; the ANOVA of a complete factorial that is mixed-level or
/// replicated; the curvature at the centre points. Not analysed, with the reason, when a
/// run has no value.
ValueAnalysis analyse_value(const PlanResult& result, std::size_t value);

}  // namespace cdpr::studies
