#include "paper/compensation_study.hpp"

#include <fmt/format.h>
#include <fmt/ostream.h>

#include <cmath>
#include <stdexcept>

#include "paper/paper_plan.hpp"
#include "paper/paper_values.hpp"
#include "studies/calibration/calibration_posterior.hpp"
#include "studies/calibration/design_study.hpp"
#include "studies/compensation/interpolation_error.hpp"
#include "studies/index/global_index.hpp"
#include "studies/output/json_output.hpp"
#include "studies/plan/responses/truth_model.hpp"

namespace cdpr::paper {

namespace {

using Design = std::pair<std::string, core::PulleyDesign>;

// SR* and DR* (Table 3), then Table 2's tests 1-8 (r_p fastest, then h, then J).
std::vector<Design> cdpr4_designs() {
  std::vector<Design> designs = {{"SR* (Table 3)", table().optimal_pulley(core::Joint::kSR)},
                                 {"DR* (Table 3)", table().optimal_pulley(core::Joint::kDR)}};
  int test = 1;
  for (core::Joint joint : {core::Joint::kSR, core::Joint::kDR}) {
    for (double h : {table().h_low, table().h_high}) {
      for (double r_p : {table().r_p_low, table().r_p_high}) designs.push_back({fmt::format("test {}", test++), {joint, h, r_p}});
    }
  }
  return designs;
}

// CoGiRo: the paper's §3 pulleys, none, and each joint's best pulley in Table 2's field as
// `cdpr study cogiro` found them on 2026-12-17 (it now finds r_p = 50.9 and 86.8 mm,
// docs/six_dof.md question 1), kept so that docs/compensation.md's numbers stay reproducible.
std::vector<Design> cogiro_designs() {
  return {{"SR (h 100, r_p 66.5)", {core::Joint::kSR, 0.1, 0.0665}},
          {"DR (h 100, r_p 66.5)", {core::Joint::kDR, 0.1, 0.0665}},
          {"no pulleys", {core::Joint::kNone, 0.0, 0.0}},
          {"best SR (h 100, r_p 54.2)", {core::Joint::kSR, 0.1, 0.0542}},
          {"best DR (h 100, r_p 88.1)", {core::Joint::kDR, 0.1, 0.0881}}};
}

// The largest box feasible for all eight of CoGiRo's plan tests as found on 2026-12-17
// (64.7 m^3; with Newton on the energy `cdpr study cogiro` now finds 465.5 m^3,
// docs/six_dof.md "RW_C"), kept for the same reason.
core::AxisBox cogiro_box() { return {core::Vec3(-5.54, -5.07, 1.76), core::Vec3(0.60, -0.15, 3.90)}; }

core::Robot compensation_cogiro(const core::PulleyDesign& pulley) {
  core::Robot robot = core::preset_robot("cogiro");
  robot.pulley = pulley;
  robot.cable_pulleys.clear();
  return robot;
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

// The uncertainty a designed calibration leaves (docs/calibration.md): 30 D-optimal poses
// among Sobol' candidates of the region, 0.1 mm noise, item 5's parameters; a tracker of
// positions only (CoGiRo's orientation unmeasured).
constexpr studies::MeasurementNoise kPositionTracker{1e-4, 1e-4, false};

std::vector<core::Robot> truths_of_calibration(const studies::StudyContext& run, const core::AxisBox& region,
                                               const CompensationSettings& s) {
  const studies::CalibrationParameters parameters({"pulleys[*].x", "pulleys[*].y", "pulleys[*].z", "cables[*].length_offset",
                                                   "cable.young_modulus[*]"},
                                                  run.robot, run.options);
  const studies::DesignRequest request{30, studies::DesignCriterion::kD, kPositionTracker, 1,
                                       studies::sobol_poses(region, s.calibration_candidates), region};
  const studies::CampaignDesign design = studies::design_campaign(parameters, run.options, request);
  std::vector<std::string> names;
  for (const studies::CalibrationParameter& p : parameters.parameters()) names.push_back(p.name);
  const studies::CalibrationPosterior posterior{run.robot, names, parameters.nominal_values(), design.predicted_covariance};
  return studies::posterior_robots(posterior, run.options, static_cast<int>(s.truth_samples), 1);
}

CompensationCase measure_case(const studies::StudyContext& run, const CompensationSettings& s, const CompensationRobot& r,
                              const std::string& tag, const Design& design) {
  CompensationCase c{design.first, design.second, 0.0, 0, 0.0, {}, {}, {}, {}, {}, {}, 0.0};
  const studies::GlobalIndex standard = studies::global_index(run, r.region, {studies::IndexRule::kGrid, s.points}, tag);
  c.standard = standard.index;
  c.standard_orientation = standard.orientation_index;
  c.standard_infeasible = standard.infeasible.size();
  const std::vector<core::Vec3> nodes = studies::index_grid(r.region, s.points).nodes();
  c.exact = studies::compensated_errors(run.robot, {run.robot}, nodes, run.options, run.engine);
  const core::GridSpec grid = studies::make_table_grid(run.robot, r.region, s.table_spacing, 1, "--table-spacing");
  const studies::CorrectionTable tab =
      studies::build_correction_table(run.robot, r.region, grid, run.options, run.engine, run.memory_budget);
  c.table_spacing = grid.spacing.maxCoeff();
  c.table = studies::table_errors(run.robot, tab, nodes, run.options);
  c.band = studies::compensated_errors(run.robot, truths_of_E(run, r.e_min, r.e_max, s.truth_samples), nodes, run.options, run.engine);
  c.e_min = studies::compensated_errors(run.robot, truths_of_E(run, r.e_min, r.e_min, 1), nodes, run.options, run.engine);
  c.e_max = studies::compensated_errors(run.robot, truths_of_E(run, r.e_max, r.e_max, 1), nodes, run.options, run.engine);
  c.calibrated = studies::compensated_errors(run.robot, truths_of_calibration(run, r.region, s), nodes, run.options, run.engine);
  return c;
}

void log_case(const studies::StudyContext& ctx, const CompensationRobot& r, const CompensationCase& c) {
  if (!ctx.log) return;
  fmt::print(*ctx.log, "{} {}: standard {:.2f} mm, compensated exact {:.2g} mm, table {:.3f} mm, E band {:.2f} mm "
                       "(E_min {:.2f}, E_max {:.2f}), designed calibration {:.3f} mm\n",
             r.robot, c.label, 1e3 * c.standard, 1e3 * c.exact.mean_error, 1e3 * c.table.mean_error, 1e3 * c.band.mean_error,
             1e3 * c.e_min.mean_error, 1e3 * c.e_max.mean_error, 1e3 * c.calibrated.mean_error);
}

// Every design of one robot; `robot_of` builds it from the design's pulley.
template <typename RobotOf>
CompensationRobot measure_robot(const studies::StudyContext& ctx, const CompensationSettings& s, CompensationRobot r,
                                const std::vector<Design>& designs, RobotOf robot_of) {
  for (std::size_t k = 0; k < designs.size(); ++k) {
    studies::StudyContext run = ctx.with_robot(robot_of(designs[k].second));
    run.options.model.strict = r.strict;
    CompensationCase c = measure_case(run, s, r, fmt::format("index_{}_{}", r.robot, k + 1), designs[k]);
    log_case(ctx, r, c);
    r.cases.push_back(c);
    const double best = r.cases[r.best_under_band].band.mean_error;
    if (std::isfinite(c.band.mean_error) && (!std::isfinite(best) || c.band.mean_error < best)) r.best_under_band = k;
  }
  return r;
}

}  // namespace

void validate(const studies::StudyContext& ctx, const CompensationSettings& s) {
  studies::validate(studies::IndexSettings{studies::IndexRule::kGrid, s.points});
  if (!(s.table_spacing > 0.0)) throw std::invalid_argument(fmt::format("--table-spacing = {} m must be > 0", s.table_spacing));
  if (s.truth_samples < 2) throw std::invalid_argument(fmt::format("--truth-samples = {} must be at least 2", s.truth_samples));
  const core::Robot cdpr4 = paper_cdpr4(ctx.robot, table().optimal_pulley(core::Joint::kSR));
  for (const auto& [robot, box] : {std::pair{cdpr4, full_run_rw_c()}, std::pair{compensation_cogiro({core::Joint::kSR, 0.1, 0.0665}), cogiro_box()}}) {
    const core::GridSpec grid = studies::make_table_grid(robot, box, s.table_spacing, 1, "--table-spacing");
    engine::require_memory("the correction table", static_cast<double>(grid.size()), sizeof(studies::TableRecord), ctx.memory_budget);
  }
}

CompensationStudyResult run_compensation_study(const studies::StudyContext& ctx, const CompensationSettings& s) {
  validate(ctx, s);
  const PaperTable& t = table();
  CompensationStudyResult result;
  const double e4 = paper_cdpr4(ctx.robot, table().optimal_pulley(core::Joint::kSR)).cable.young_modulus;
  result.cdpr4 = measure_robot(ctx, s, {"CDPR4", full_run_rw_c(), e4, t.e_min, t.e_max, ctx.options.model.strict, {}, 0},
                               cdpr4_designs(),
                               [&](const core::PulleyDesign& p) { return paper_cdpr4(ctx.robot, p); });
  // CoGiRo's own cable, with the paper's band in proportion: E (1 -+ 35 / 102.2); its model
  // as `cdpr study cogiro` has it (not strict), whose box this is.
  const double e = core::preset_robot("cogiro").cable.young_modulus;
  result.cogiro = measure_robot(ctx, s, {"CoGiRo", cogiro_box(), e, e * t.e_min / t.e_nominal, e * t.e_max / t.e_nominal, false, {}, 0},
                                cogiro_designs(), [](const core::PulleyDesign& p) { return compensation_cogiro(p); });
  return result;
}

namespace {

nlohmann::json errors_json(const studies::CompensatedErrors& e) {
  return {{"mean_error", studies::number_or_null(e.mean_error)}, {"max_error", e.max_error},
          {"mean_orientation_error", studies::number_or_null(e.mean_orientation_error)}, {"pairs", e.pairs},
          {"failures", e.failures}};
}


nlohmann::json robot_json(const CompensationRobot& r) {
  nlohmann::json cases = nlohmann::json::array();
  for (const CompensationCase& c : r.cases) {
    cases.push_back({{"robot", c.label}, {"joint", core::to_string(c.pulley.joint)}, {"h", c.pulley.lever_arm},
                     {"r_p", c.pulley.radius}, {"standard_index", c.standard},
                     {"standard_orientation_index", c.standard_orientation},
                     {"standard_infeasible_nodes", c.standard_infeasible}, {"compensated_exact", errors_json(c.exact)},
                     {"compensated_table", errors_json(c.table)}, {"table_spacing", c.table_spacing},
                     {"compensated_E_band", errors_json(c.band)}, {"compensated_E_min", errors_json(c.e_min)},
                     {"compensated_designed_calibration", errors_json(c.calibrated)},
                     {"compensated_E_max", errors_json(c.e_max)}});
  }
  return {{"region", studies::box_json(r.region)},
          {"E_model", r.e_model},
          {"E_band", {r.e_min, r.e_max}},
          {"strict", r.strict},
          {"cases", cases},
          {"best_under_E_band", r.cases.empty() ? nlohmann::json(nullptr) : nlohmann::json(r.cases[r.best_under_band].label)}};
}

}  // namespace

nlohmann::json compensation_summary_json(const CompensationStudyResult& r) {
  return {{"study", "compensation"},
          {"cdpr4", robot_json(r.cdpr4)},
          {"cogiro", robot_json(r.cogiro)},
          {"note", "indices in m over the region's grid (CDPR4: RW_C of the paper study's full run; CoGiRo: the common "
                   "feasible box of its plan, docs/six_dof.md); the compensated ones are means over the (truth, node) "
                   "pairs whose equilibrium is feasible, failures counted; E_band: the controller's model has E_model, "
                   "the truth E uniform in E_band (Latin hypercube); designed_calibration: the controller's model is the "
                   "nominal, the truth drawn (truth_samples) from the predicted covariance of a 30-pose D-optimal "
                   "calibration at 0.1 mm of the pulley points, length offsets and E per cable; orientation errors in rad "
                   "(CoGiRo)"}};
}

}  // namespace cdpr::paper
