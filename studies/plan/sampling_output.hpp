#pragma once
// What `cdpr run` writes for a sampling design: the design and the Sobol' indices, Morris
// effects and distributions in summary.json, their tables in report.md, and the figures
// (Sobol' bars with intervals, convergence with N, Morris mu*-sigma, histograms).

#include <nlohmann/json.hpp>
#include <string>

#include "studies/plan/plan_run.hpp"

namespace cdpr::studies {

nlohmann::json sampling_design_json(const PlanResult& result);
/// Adds "sobol", "sobol_convergence", "morris" and "statistics" per response value.
void add_sampling_analyses(const PlanResult& result, nlohmann::json* summary);
std::string sampling_report_markdown(const PlanResult& result);
void write_sampling_figures(const std::string& dir, const PlanResult& result);

}  // namespace cdpr::studies
