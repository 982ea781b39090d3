#pragma once
// Experiments whose responses are measured, not modelled: the run sheet a plan's design
// gives (to take to a real robot), and the analysis of the values that come back, with the
// same effects, ANOVA, response surfaces, expectations and outputs as `cdpr run`.

#include <string>

#include "studies/plan/plan_run.hpp"

namespace cdpr::studies {

/// The plan's runs (factorial or response-surface designs), each robot configured and
/// validated, without values. @throws std::invalid_argument for a sampling design, or as
/// validate_plan.
PlanResult plan_design(const StudyContext& ctx, const Plan& plan);

/// The run sheet: one row per run in run order (run_order, standard_order, replicate, centre,
/// each factor's level in natural units, then an empty column per response value to fill in).
void write_run_sheet(const std::string& path, const PlanResult& design);

/// The plan analysed on measured values: FILE.csv has a standard_order column (1 to N, each run
/// once), a column per response value, and may keep the run sheet's factor columns, which must
/// then hold each run's levels.
/// @throws std::invalid_argument naming the file, line and column: a missing or duplicated run,
///         a run number out of range, a response column missing, a value that is not a finite
///         number, a factor level that is not the design's.
PlanResult analyse_measured(const StudyContext& ctx, const Plan& plan, const std::string& responses_csv);

}  // namespace cdpr::studies
