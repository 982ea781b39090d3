#include "paper/cogiro_study.hpp"

#include <fmt/format.h>
#include <fmt/ostream.h>
#include <fmt/ranges.h>

#include <algorithm>
#include <cmath>

#include "paper/paper_plan.hpp"
#include "paper/paper_values.hpp"
#include "paper/section3_studies.hpp"
#include "studies/plane/plane_codec.hpp"
#include "studies/volume/volume_codec.hpp"

namespace cdpr::paper {

using studies::StudyContext;

CogiroSettings::CogiroSettings() {
  plan.index = {studies::IndexRule::kSurrogate, 8000, studies::kEveryCableFastIndexCells, 1024};
  plan.rw_max.spacing = 0.2;
  volume.limits = {0.05, 0.1, 0.15};
  volume.orientation_limits = {0.002, 0.005, 0.01};
  volume.spacing = 0.2;
  volume.orientation_curve_max = 0.1;
}

CogiroSettings resolved(const CogiroSettings& settings) {
  if (!settings.quick) return settings;
  CogiroSettings quick = settings;
  quick.plan.index.points = 512;
  quick.plan.index.cells = 2;
  quick.plan.rw_max.spacing = 1.0;
  quick.plane.n = 11;
  quick.volume.spacing = 1.0;
  quick.volume.convergence_check = false;
  quick.n_rp = quick.n_h = 3;
  quick.search = false;
  return quick;
}

OptimumSettings optimum_settings(const CogiroSettings& settings) {
  OptimumSettings optimum;
  optimum.index = settings.plan.index;
  optimum.rw_max = settings.plan.rw_max;
  optimum.n_rp = settings.n_rp;
  optimum.n_h = settings.n_h;
  optimum.refine = settings.search;
  return optimum;
}

core::Robot cogiro_with(const core::Robot& base, const core::PulleyDesign& pulley) {
  if (!base.rigid_platform()) {
    throw std::invalid_argument(fmt::format("cogiro study: robot \"{}\" is a point mass; the study needs CoGiRo's "
                                            "rigid platform", base.name));
  }
  core::Robot robot = base;
  robot.pulley = pulley;
  robot.cable_pulleys.clear();
  core::validate(robot);
  return robot;
}

std::vector<core::PulleyDesign> cogiro_pulleys(const core::Robot& base) {
  return {{core::Joint::kSR, base.pulley.lever_arm, base.pulley.radius},
          {core::Joint::kDR, base.pulley.lever_arm, base.pulley.radius},
          {core::Joint::kNone, 0.0, 0.0}};
}

const CogiroConfiguration& CogiroResult::of(core::Joint joint) const {
  for (const CogiroConfiguration& c : configurations) {
    if (c.robot.pulley.joint == joint) return c;
  }
  throw std::invalid_argument("cogiro study: no configuration with joint " + core::to_string(joint));
}

namespace {

RobotOfPulley robot_of(const core::Robot& base) {
  return [base](const core::PulleyDesign& pulley) { return cogiro_with(base, pulley); };
}

// The plane and the volume of one configuration, each a stage written into <joint>/plane and
// <joint>/volume.
CogiroConfiguration run_configuration(const StudyContext& base, const core::Robot& robot, const CogiroSettings& s) {
  CogiroConfiguration c;
  c.robot = robot;
  const StudyContext ctx = base.with_robot(robot);
  c.name = ctx.configuration();
  const std::string dir = base.out_dir + "/" + core::to_string(robot.pulley.joint);
  if (base.log) fmt::print(*base.log, "{}: plane z = {:g} m and volume at {:g} m cells\n", c.name, s.plane.z.value_or(NAN), s.volume.spacing);
  c.plane = ctx.stage<studies::PlaneSummary>(c.name + "/plane", fmt::format("plane z {} n {}", s.plane.z.value_or(NAN), s.plane.n),
                                             [&] { return run_plane(ctx.in(dir + "/plane"), s.plane); });
  c.volume = ctx.stage<studies::VolumeSummary>(c.name + "/volume", studies::volume_key(s.volume),
                                               [&] { return run_volume(ctx.in(dir + "/volume"), s.volume); });
  return c;
}

}  // namespace

void validate(const StudyContext& ctx, const CogiroSettings& given) {
  const CogiroSettings s = resolved(given);
  for (const core::PulleyDesign& pulley : cogiro_pulleys(ctx.robot)) {
    const StudyContext run = ctx.with_robot(cogiro_with(ctx.robot, pulley));
    studies::plane_grid(run, s.plane);
    studies::validate(run, s.volume);
  }
  studies::validate(ctx, s.plan);
  validate(ctx, optimum_settings(s));
}

CogiroResult run_cogiro(const StudyContext& ctx, const CogiroSettings& given) {
  validate(ctx, given);
  const CogiroSettings s = resolved(given);
  CogiroResult result(paper_experiment_on(robot_of(ctx.robot)));
  for (const core::PulleyDesign& pulley : cogiro_pulleys(ctx.robot)) {
    result.configurations.push_back(run_configuration(ctx, cogiro_with(ctx.robot, pulley), s));
  }
  if (ctx.log) fmt::print(*ctx.log, "the paper's 2^3 plan on CoGiRo: RW_max of each test, RW_C, both indices\n");
  // RW_C is the largest box feasible for all eight tests: CoGiRo's feasible workspaces have
  // holes (lines of unstable equilibria, slack cables), and with every node solved the eight
  // RW_max need not meet (at 0.2 m: tests 1 and 3 lie on either side of x = -1.2 m).
  studies::common_feasible_workspace(ctx, result.experiment, s.plan.rw_max, &result.plan);
  studies::run_indices(ctx, result.experiment, s.plan.index, &result.plan);
  for (CogiroConfiguration& c : result.configurations) {
    const StudyContext run = ctx.with_robot(c.robot);
    c.index = studies::global_index(run, result.plan.rw_c, s.plan.index, "index_" + c.name);
    if (ctx.log) studies::log_index(*ctx.log, "over RW_C,", run, c.index);
  }
  if (ctx.log) {
    fmt::print(*ctx.log, "the (r_p, h) maps: {} x {} cells per joint{}\n", s.n_rp, s.n_h,
               s.search ? ", then the optimum's search in the field" : "");
  }
  OptimumProblem problem{"CoGiRo", robot_of(ctx.robot), result.experiment, result.plan.rw_c, {core::Joint::kSR, core::Joint::kDR}};
  result.optimum = run_optimum(ctx, problem, optimum_settings(s));
  return result;
}

namespace {

std::vector<doe::EffectEstimate> ranked(std::vector<doe::EffectEstimate> effects) {
  std::stable_sort(effects.begin(), effects.end(), [](const doe::EffectEstimate& a, const doe::EffectEstimate& b) {
    return std::abs(a.value) > std::abs(b.value);
  });
  return effects;
}

CogiroLine line_of(core::Joint joint, const MinimaLine& per_r_p, const MinimaLine& per_h) {
  return {joint, per_r_p.line, per_h.line, per_r_p.rp_interior.size(), per_h.rp_interior.size(),
          table().optimum(joint)->slope};
}

// The mean response of each joint's four tests.
CogiroAnswers::Joints plan_means(const CogiroResult& result, bool orientation) {
  const doe::FactorialPlan& plan = result.experiment.plan.plan();
  CogiroAnswers::Joints means;
  for (std::size_t run = 0; run < result.plan.runs.size(); ++run) {
    const studies::GlobalIndex& g = result.plan.runs[run].index;
    const double value = (orientation ? g.orientation_index : g.index) / 4.0;
    (plan.label(run, plan.factor_index("J")) == "dr" ? means.dr : means.sr) += value;
  }
  return means;
}

}  // namespace

CogiroAnswers cogiro_answers(const CogiroResult& result) {
  CogiroAnswers a;
  const CogiroConfiguration &sr = result.of(core::Joint::kSR), &dr = result.of(core::Joint::kDR);
  a.position = {sr.index.index, dr.index.index};
  a.orientation = {sr.index.orientation_index, dr.index.orientation_index};
  a.plan_position = plan_means(result, false);
  a.plan_orientation = plan_means(result, true);
  a.optimum = {result.optimum.of(core::Joint::kSR).best.index, result.optimum.of(core::Joint::kDR).best.index};
  a.position_ranking = ranked(result.plan.effects.effects);
  if (result.plan.orientation_effects) a.orientation_ranking = ranked(result.plan.orientation_effects->effects);
  for (const JointOptimum& j : result.optimum.joints) {
    a.position_lines.push_back(line_of(j.joint, j.per_r_p, j.per_h));
    if (!j.orientation) continue;
    a.orientation_lines.push_back(line_of(j.joint, j.orientation->per_r_p, j.orientation->per_h));
    if (j.orientation->best) (j.joint == core::Joint::kDR ? a.optimum_orientation.dr : a.optimum_orientation.sr) = j.orientation->best->index;
  }
  return a;
}

}  // namespace cdpr::paper
