#pragma once
// What `cdpr run` writes: runs.csv (one row per run), summary.json, report.md and, per
// response, the Pareto chart of the effects, the half-normal plot, the main-effect and
// interaction plots (as FrF2 draws them).

#include <nlohmann/json.hpp>
#include <string>

#include "studies/plan/plan_run.hpp"

namespace cdpr::studies {

nlohmann::json plan_summary_json(const PlanResult& result);
std::string plan_report_markdown(const PlanResult& result);

/// One line of an ANOVA table: {"term", "sum_of_squares", "degrees_of_freedom", "mean_square",
/// "f", "p"} (null where not a number); and as a row of report.md's tables.
nlohmann::json anova_row_json(const doe::AnovaRow& row);
std::string anova_row_markdown(const doe::AnovaRow& row);

/// Writes runs.csv, summary.json, report.md and the figures into ctx.out_dir.
void write_plan(const StudyContext& ctx, const PlanResult& result);

}  // namespace cdpr::studies
