#include "studies/plan/measured_plan.hpp"

#include <fmt/format.h>
#include <fmt/os.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "studies/numeric_csv.hpp"
#include "studies/plan/expectation_check.hpp"
#include "studies/plan/plan_analysis.hpp"

namespace cdpr::studies {

namespace {

// Each run's row of the table, by standard order, every run exactly once.
std::vector<std::size_t> rows_by_run(const TextTable& t, std::size_t runs) {
  const std::size_t column = t.require("standard_order");
  std::vector<std::size_t> row_of(runs, t.rows.size());
  for (std::size_t r = 0; r < t.rows.size(); ++r) {
    const double order = t.number(r, column);
    if (order != std::floor(order) || order < 1 || order > static_cast<double>(runs)) {
      throw std::invalid_argument(fmt::format("{}:{}: standard_order {} is not a run of the plan (1 to {})", t.source, t.lines[r],
                                              t.rows[r][column], runs));
    }
    const auto run = static_cast<std::size_t>(order) - 1;
    if (row_of[run] != t.rows.size()) {
      throw std::invalid_argument(fmt::format("{}:{}: run {} (standard order) again: it is on line {} already", t.source,
                                              t.lines[r], run + 1, t.lines[row_of[run]]));
    }
    row_of[run] = r;
  }
  for (std::size_t run = 0; run < runs; ++run) {
    if (row_of[run] == t.rows.size()) {
      throw std::invalid_argument(fmt::format("{}: run {} (standard order) is missing: the plan has {} runs", t.source, run + 1, runs));
    }
  }
  return row_of;
}

// The run sheet's factor columns, where kept, must hold the design's levels.
void check_levels(const TextTable& t, const Plan& plan, const PlanRun& run, std::size_t r) {
  for (std::size_t f = 0; f < plan.factors.size(); ++f) {
    const int column = t.find(plan.factors[f].name);
    // A lab's sheet may round what the run sheet wrote: 1e-9 of the level.
    if (column < 0 || same_level(t.rows[r][static_cast<std::size_t>(column)], run.levels[f], 1e-9)) continue;
    throw std::invalid_argument(fmt::format("{}:{}: {} = {} for run {} (standard order), whose level is {}", t.source, t.lines[r],
                                            plan.factors[f].name, t.rows[r][static_cast<std::size_t>(column)],
                                            run.standard_order + 1, run.levels[f]));
  }
}

// A response or factor named like another column would be read from the wrong one; a comma
// would shift the run sheet's columns.
void require_distinct_columns(const PlanResult& design) {
  std::vector<std::string> names{"run_order", "standard_order", "replicate", "centre"};
  for (const PlanFactor& f : design.plan.factors) names.push_back(f.name);
  for (const std::string& v : design.value_names) names.push_back(v);
  for (std::size_t i = 0; i < names.size(); ++i) {
    if (names[i].find(',') != std::string::npos) {
      throw std::invalid_argument(fmt::format("{}: \"{}\" has a comma: it cannot name a column of the run sheet", design.plan.source, names[i]));
    }
    for (std::size_t j = 0; j < i; ++j) {
      if (names[i] == names[j]) {
        throw std::invalid_argument(fmt::format("{}: two columns of the run sheet are named \"{}\": rename the factor or response",
                                                design.plan.source, names[i]));
      }
    }
  }
}

}  // namespace

PlanResult plan_design(const StudyContext& ctx, const Plan& plan) {
  if (plan.design.sampling()) {
    throw std::invalid_argument(fmt::format("{}: a {} design draws its runs as it goes: a run sheet is for factorial and "
                                            "response-surface designs", plan.source, to_string(plan.design.type)));
  }
  validate_plan(ctx, plan);
  PlanResult design = plan_runs(plan);
  require_distinct_columns(design);
  return design;
}

void write_run_sheet(const std::string& path, const PlanResult& design) {
  std::vector<const PlanRun*> runs;
  for (const PlanRun& run : design.runs) runs.push_back(&run);
  std::sort(runs.begin(), runs.end(), [](const PlanRun* a, const PlanRun* b) { return a->run_order < b->run_order; });
  auto out = fmt::output_file(path);
  out.print("run_order,standard_order,replicate,centre");
  for (const PlanFactor& f : design.plan.factors) out.print(",{}", f.name);
  for (const std::string& name : design.value_names) out.print(",{}", name);
  out.print("\n");
  for (const PlanRun* run : runs) {
    out.print("{},{},{},{}", run->run_order + 1, run->standard_order + 1, run->replicate + 1, run->centre ? 1 : 0);
    for (const std::string& level : run->levels) out.print(",{}", level);
    for (std::size_t v = 0; v < design.value_names.size(); ++v) out.print(",");
    out.print("\n");
  }
}

PlanResult analyse_measured(const StudyContext& ctx, const Plan& plan, const std::string& responses_csv) {
  PlanResult result = plan_design(ctx, plan);
  const TextTable t = read_text_csv(responses_csv);
  const std::vector<std::size_t> row_of = rows_by_run(t, result.runs.size());
  std::vector<std::size_t> columns;
  for (const std::string& name : result.value_names) columns.push_back(t.require(name));
  for (PlanRun& run : result.runs) {
    const std::size_t r = row_of[run.standard_order];
    check_levels(t, plan, run, r);
    for (const std::size_t c : columns) run.values.push_back(t.number(r, c));
    run.errors.assign(columns.size(), std::nan(""));
  }
  for (std::size_t v = 0; v < result.value_names.size(); ++v) result.analyses.push_back(analyse_value(result, v));
  result.expectations = check_expectations(result);
  return result;
}

}  // namespace cdpr::studies
