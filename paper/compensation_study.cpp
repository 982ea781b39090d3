#include "paper/compensation_study.hpp"

#include <fmt/format.h>
#include <fmt/ostream.h>

#include <cmath>
#include <stdexcept>

#include "paper/paper_plan.hpp"
#include "paper/paper_values.hpp"
#include "studies/compensation/interpolation_error.hpp"
#include "studies/index/global_index.hpp"
#include "studies/output/json_output.hpp"
#include "studies/plan/responses/truth_model.hpp"

namespace cdpr::paper {

namespace {

// SR* and DR* (Table 3), then Table 2's tests 1-8 (r_p fastest, then h, then J).
std::vector<std::pair<std::string, core::PulleyDesign>> compensation_designs() {
  std::vector<std::pair<std::string, core::PulleyDesign>> designs = {
      {"SR* (Table 3)", table().optimal_pulley(core::Joint::kSR)}, {"DR* (Table 3)", table().optimal_pulley(core::Joint::kDR)}};
  int test = 1;
  for (core::Joint joint : {core::Joint::kSR, core::Joint::kDR}) {
    for (double h : {table().h_low, table().h_high}) {
      for (double r_p : {table().r_p_low, table().r_p_high}) designs.push_back({fmt::format("test {}", test++), {joint, h, r_p}});
    }
  }
  return designs;
}

// Truth robots: E drawn in [low, high] (a Latin hypercube of `samples`), or one E when low = high.
std::vector<core::Robot> truths_of_E(const studies::StudyContext& run, double low, double high, std::size_t samples) {
  if (low == high) {
    core::Robot truth = run.robot;
    truth.cable.young_modulus = low;
    truth.cable_young_modulus.clear();
    return {truth};
  }
  studies::TruthModel model;
  model.parameters = {"cable.young_modulus"};
  model.distributions = {sensitivity::Distribution::uniform(low, high)};
  model.samples = samples;
  return model.draws(run.robot, run.options);
}

CompensationCase measure_case(const studies::StudyContext& ctx, const CompensationSettings& s, const core::AxisBox& rw_c,
                              std::size_t k, const std::pair<std::string, core::PulleyDesign>& design) {
  CompensationCase c{design.first, design.second, 0.0, 0, {}, {}, {}, {}, {}, 0.0};
  const studies::StudyContext run = ctx.with_robot(paper_cdpr4(ctx.robot, design.second));
  const studies::GlobalIndex standard = studies::global_index(run, rw_c, {studies::IndexRule::kGrid, s.points}, fmt::format("index_{}", k + 1));
  c.standard = standard.index;
  c.standard_infeasible = standard.infeasible.size();
  const std::vector<core::Vec3> nodes = studies::index_grid(rw_c, s.points).nodes();
  c.exact = studies::compensated_errors(run.robot, {run.robot}, nodes, run.options, run.engine);
  const studies::TableGrid grid = studies::make_table_grid(run.robot, rw_c.min, rw_c.max, s.table_spacing);
  const studies::CorrectionTable tab = studies::build_correction_table(run.robot, grid, run.options, run.engine, ctx.memory_budget);
  c.table_spacing = grid.spacing.maxCoeff();
  c.table = studies::table_errors(run.robot, tab, nodes, run.options);
  const PaperTable& t = table();
  c.band = studies::compensated_errors(run.robot, truths_of_E(run, t.e_min, t.e_max, s.truth_samples), nodes, run.options, run.engine);
  c.e_min = studies::compensated_errors(run.robot, truths_of_E(run, t.e_min, t.e_min, 1), nodes, run.options, run.engine);
  c.e_max = studies::compensated_errors(run.robot, truths_of_E(run, t.e_max, t.e_max, 1), nodes, run.options, run.engine);
  return c;
}

}  // namespace

void validate(const studies::StudyContext& ctx, const CompensationSettings& s) {
  studies::validate(studies::IndexSettings{studies::IndexRule::kGrid, s.points});
  if (!(s.table_spacing > 0.0)) throw std::invalid_argument(fmt::format("--table-spacing = {} m must be > 0", s.table_spacing));
  if (s.truth_samples < 2) throw std::invalid_argument(fmt::format("--truth-samples = {} must be at least 2", s.truth_samples));
  const core::Robot robot = paper_cdpr4(ctx.robot, table().optimal_pulley(core::Joint::kSR));
  const core::AxisBox rw_c = full_run_rw_c();
  const studies::TableGrid grid = studies::make_table_grid(robot, rw_c.min, rw_c.max, s.table_spacing);
  engine::require_memory("the correction table", static_cast<double>(grid.size()), sizeof(studies::TableRecord), ctx.memory_budget);
}

CompensationStudyResult run_compensation_study(const studies::StudyContext& ctx, const CompensationSettings& s) {
  validate(ctx, s);
  CompensationStudyResult result;
  result.rw_c = full_run_rw_c();
  result.e_model = ctx.robot.cable.young_modulus;
  result.e_min = table().e_min;
  result.e_max = table().e_max;
  const auto designs = compensation_designs();
  for (std::size_t k = 0; k < designs.size(); ++k) {
    CompensationCase c = measure_case(ctx, s, result.rw_c, k, designs[k]);
    if (ctx.log) {
      fmt::print(*ctx.log, "{}: standard {:.2f} mm, compensated exact {:.2g} mm, table {:.3f} mm, E band {:.2f} mm "
                           "(E_min {:.2f}, E_max {:.2f})\n",
                 c.label, 1e3 * c.standard, 1e3 * c.exact.mean_error, 1e3 * c.table.mean_error, 1e3 * c.band.mean_error,
                 1e3 * c.e_min.mean_error, 1e3 * c.e_max.mean_error);
    }
    result.cases.push_back(c);
    if (c.band.mean_error < result.cases[result.best_under_band].band.mean_error) result.best_under_band = k;
  }
  return result;
}

namespace {

nlohmann::json errors_json(const studies::CompensatedErrors& e) {
  return {{"mean_error", studies::number_or_null(e.mean_error)}, {"max_error", e.max_error}, {"pairs", e.pairs},
          {"failures", e.failures}};
}

}  // namespace

nlohmann::json compensation_summary_json(const CompensationStudyResult& r) {
  nlohmann::json cases = nlohmann::json::array();
  for (const CompensationCase& c : r.cases) {
    cases.push_back({{"robot", c.label}, {"joint", core::to_string(c.pulley.joint)}, {"h", c.pulley.lever_arm},
                     {"r_p", c.pulley.radius}, {"standard_index", c.standard},
                     {"standard_infeasible_nodes", c.standard_infeasible}, {"compensated_exact", errors_json(c.exact)},
                     {"compensated_table", errors_json(c.table)}, {"table_spacing", c.table_spacing},
                     {"compensated_E_band", errors_json(c.band)},
                     {"compensated_E_min", errors_json(c.e_min)}, {"compensated_E_max", errors_json(c.e_max)}});
  }
  return {{"study", "compensation"},
          {"rw_c", studies::box_json(r.rw_c)},
          {"E_model", r.e_model},
          {"E_band", {r.e_min, r.e_max}},
          {"cases", cases},
          {"best_under_E_band", r.cases.empty() ? nlohmann::json(nullptr) : nlohmann::json(r.cases[r.best_under_band].label)},
          {"not_computed", "the calibration case (a 30-pose designed calibration's uncertainty) waits for the calibration "
                           "issue"},
          {"note", "indices in m over RW_C's grid; the compensated ones are means over the (truth, node) pairs whose "
                   "equilibrium is feasible, failures counted; E_band: the controller's model has E_model, the truth "
                   "E uniform in E_band (Latin hypercube)"}};
}

}  // namespace cdpr::paper
