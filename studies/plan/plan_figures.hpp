#pragma once
// The figures of a plan's report, per response value: Pareto chart of the effects (Lenth's ME
// and SME), half-normal plot, main-effect plot, interaction plots.

#include <string>

#include "studies/plan/plan_run.hpp"

namespace cdpr::studies {

/// A file-safe form of a value name ("errors[2]" -> "errors_2_").
std::string file_safe(const std::string& name);

/// An axis label of a plan's response value: "NAME (UNIT)" with the unit of the response that
/// gives it (PlanResponse::unit), "NAME" for an expression's value.
std::string value_axis(const Plan& plan, const std::string& value_name);

/// Writes the data and gnuplot scripts (rendered to PNG when gnuplot is installed) into dir.
void write_plan_figures(const std::string& dir, const PlanResult& result);

}  // namespace cdpr::studies
