#include "studies/plan/plan_run.hpp"

#include <fmt/format.h>
#include <fmt/ostream.h>

#include <fmt/ranges.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <limits>

#include "core/robot/robot_file.hpp"
#include "doe/minimum_aberration.hpp"
#include "doe/plackett_burman.hpp"
#include "studies/plan/expectation_check.hpp"
#include "studies/plan/plan_codec.hpp"
#include "doe/run_order.hpp"
#include "core/model/parameters.hpp"
#include "studies/plan/plan_analysis.hpp"
#include "studies/plan/plan_responses.hpp"
#include "studies/plan/sampling_run.hpp"
#include "studies/sharded_stages.hpp"
#include "studies/workspace/workspace_codec.hpp"
#include "studies/workspace/workspace_study.hpp"

namespace cdpr::studies {

namespace {

std::vector<doe::Factor> doe_factors(const Plan& plan) {
  std::vector<doe::Factor> out;
  for (const PlanFactor& f : plan.factors) {
    out.push_back(f.categorical() ? doe::Factor::categorical(f.name, f.labels) : doe::Factor::numeric(f.name, f.levels));
  }
  return out;
}

bool all_two_level(const Plan& plan) {
  for (const PlanFactor& f : plan.factors) {
    if (f.level_count() != 2) return false;
  }
  return true;
}

void require_two_level(const Plan& plan, const char* design) {
  for (const PlanFactor& f : plan.factors) {
    if (f.level_count() != 2) {
      throw std::invalid_argument(fmt::format("{}: a {} design needs two-level factors; factor \"{}\" has {} levels",
                                              plan.source, design, f.name, f.level_count()));
    }
  }
}

std::vector<std::string> factor_names(const Plan& plan) {
  std::vector<std::string> names;
  for (const PlanFactor& f : plan.factors) names.push_back(f.name);
  return names;
}

// The text of a factor's level in row `row` (or its centre).
std::string level_text(const PlanFactor& f, const doe::FactorialPlan& rows, std::size_t row, std::size_t column, bool centre) {
  if (centre) return fmt::format("{:g}", 0.5 * (f.levels[0] + f.levels[1]));
  const std::size_t level = rows.level_index(row, column);
  return f.categorical() ? f.labels[level] : fmt::format("{}", f.levels[level]);  // shortest text that reads back exactly
}

doe::CompositeKind composite_kind(const std::string& name) {
  if (name == "face") return doe::CompositeKind::kFaceCentred;
  return name == "inscribed" ? doe::CompositeKind::kInscribed : doe::CompositeKind::kCircumscribed;
}

// The coded runs of a response-surface design (its centre points included).
doe::SurfaceDesign surface_design(const Plan& plan) {
  const char* type = plan.design.type == DesignType::kCentralComposite ? "ccd" : "response-surface";
  require_two_level(plan, type);
  for (const PlanFactor& f : plan.factors) {
    if (f.categorical()) {
      throw std::invalid_argument(fmt::format("{}: a response surface needs numeric factors; factor \"{}\" has labels",
                                              plan.source, f.name));
    }
  }
  const int k = static_cast<int>(plan.factors.size());
  const int centre = plan.design.center_points;
  try {
    const auto checked = [](doe::SurfaceDesign d) {
      doe::require_second_order_design(d.coded);
      return d;
    };
    switch (plan.design.type) {
      case DesignType::kCentralComposite:
        return checked(doe::central_composite(k, composite_kind(plan.design.composite), centre, plan.design.alpha));
      case DesignType::kBoxBehnken: return checked(doe::box_behnken(k, centre));
      case DesignType::kThreeLevel: return checked(doe::grid_design(std::vector<int>(static_cast<std::size_t>(k), 3), centre));
      case DesignType::kGrid:
        return checked(doe::grid_design(std::vector<int>(static_cast<std::size_t>(k), plan.design.levels), centre));
      case DesignType::kFull:
      case DesignType::kFractional:
      case DesignType::kPlackettBurman:
      case DesignType::kSobol:
      case DesignType::kMorris:
      case DesignType::kLatinHypercube: break;
    }
  } catch (const std::invalid_argument& e) {
    throw std::invalid_argument(fmt::format("{}: design: {}", plan.source, e.what()));
  }
  throw std::logic_error("surface_design: not a response-surface design");
}

}  // namespace

double natural_level(const PlanFactor& factor, double coded) {
  const double low = factor.levels[0], high = factor.levels[1];
  if (coded == -1.0) return low;  // the levels as written, to the bit
  if (coded == 1.0) return high;
  const double x = 0.5 * (low + high) + 0.5 * (high - low) * coded;
  return std::abs(x) < 1e-12 * std::abs(high - low) ? 0.0 : x;  // no round-off left at a zero level
}

bool same_level(const std::string& written, const std::string& level, double relative) {
  if (written == level) return true;
  char* end_a = nullptr;
  char* end_b = nullptr;
  const double a = std::strtod(written.c_str(), &end_a), b = std::strtod(level.c_str(), &end_b);
  return end_a != written.c_str() && end_b != level.c_str() && *end_a == '\0' && *end_b == '\0' &&
         std::abs(a - b) <= relative * std::max(std::abs(a), std::abs(b));
}

void configure_run(const Plan& plan, const core::Robot& base, PlanRun* run) {
  const std::vector<std::string>& levels = run->levels;
  run->robot = base;
  run->options = plan_options(plan);
  for (std::size_t f = 0; f < plan.factors.size(); ++f) {
    const PlanFactor& factor = plan.factors[f];
    if (factor.free()) continue;  // a variable of the expressions only
    const core::Parameter parameter(factor.parameter, base.cable_count());
    try {
      if (factor.categorical()) parameter.apply(levels[f], &run->robot, &run->options);
      else parameter.apply(std::stod(levels[f]), &run->robot, &run->options);
      core::validate(run->robot);
    } catch (const std::invalid_argument& e) {
      throw std::invalid_argument(fmt::format("{}: factor \"{}\" ({}) at level {}: {}", plan.source, factor.name,
                                              factor.parameter, levels[f], e.what()));
    }
  }
}

std::vector<double> factor_values(const Plan& plan, const PlanRun& run) {
  std::vector<double> out;
  for (std::size_t f = 0; f < plan.factors.size(); ++f) {
    out.push_back(plan.factors[f].categorical() ? std::numeric_limits<double>::quiet_NaN() : std::stod(run.levels[f]));
  }
  return out;
}

namespace {

// Standard order as built, the randomised run order, and each run's robot.
std::vector<PlanRun> ordered_runs(const Plan& plan, std::vector<PlanRun> runs, const core::Robot& base) {
  const doe::RunOrder order = doe::RunOrder::randomised(runs.size(), plan.design.seed);
  for (std::size_t i = 0; i < runs.size(); ++i) {
    runs[i].standard_order = i;
    runs[i].run_order = order.position(i);
    configure_run(plan, base, &runs[i]);
  }
  return runs;
}

// The runs of a response-surface design, each replicate of its coded runs.
std::vector<PlanRun> surface_runs(const Plan& plan, const doe::SurfaceDesign& design) {
  std::vector<PlanRun> runs;
  for (int replicate = 0; replicate < plan.design.replicates; ++replicate) {
    for (Eigen::Index row = 0; row < design.coded.rows(); ++row) {
      PlanRun run;
      run.row = static_cast<std::size_t>(row);
      run.replicate = replicate;
      run.centre = design.kinds[static_cast<std::size_t>(row)] == doe::RunKind::kCentre;
      for (std::size_t f = 0; f < plan.factors.size(); ++f) {
        run.levels.push_back(fmt::format("{}", natural_level(plan.factors[f], design.coded(row, static_cast<Eigen::Index>(f)))));
      }
      runs.push_back(run);
    }
  }
  return runs;
}

std::vector<PlanRun> design_runs(const Plan& plan, const DesignTable& design, const core::Robot& base) {
  if (design.surface) return ordered_runs(plan, surface_runs(plan, *design.surface), base);
  std::vector<PlanRun> runs;
  const std::size_t rows = design.rows.run_count();
  for (int replicate = 0; replicate < plan.design.replicates; ++replicate) {
    for (std::size_t row = 0; row < rows; ++row) {
      PlanRun run;
      run.row = row;
      run.replicate = replicate;
      for (std::size_t f = 0; f < plan.factors.size(); ++f) run.levels.push_back(level_text(plan.factors[f], design.rows, row, f, false));
      runs.push_back(run);
    }
  }
  for (int c = 0; c < plan.design.center_points; ++c) {
    PlanRun run;
    run.row = rows;  // the centre: one distinct run past the rows
    run.centre = true;
    run.replicate = c;
    for (std::size_t f = 0; f < plan.factors.size(); ++f) run.levels.push_back(level_text(plan.factors[f], design.rows, 0, f, true));
    runs.push_back(run);
  }
  return ordered_runs(plan, std::move(runs), base);
}


}  // namespace

DesignTable design_table(const Plan& plan) {
  DesignTable t{doe_factors(plan), std::nullopt, doe::full_factorial(doe_factors(plan)), false, std::nullopt};
  switch (plan.design.type) {
    case DesignType::kFull:
      if (all_two_level(plan)) t.two_level.emplace(t.factors);
      break;
    case DesignType::kFractional: {
      require_two_level(plan, "fractional");
      const std::vector<std::string> generators =
          plan.design.resolution ? doe::minimum_aberration_generators(factor_names(plan), *plan.design.resolution)
                                 : plan.design.generators;
      t.two_level.emplace(t.factors, generators);
      break;
    }
    case DesignType::kPlackettBurman:
      require_two_level(plan, "plackett_burman");
      t.rows = doe::plackett_burman(t.factors);
      t.screening = true;
      break;
    case DesignType::kSobol:
    case DesignType::kMorris:
    case DesignType::kLatinHypercube: throw std::logic_error("design_table: a sampling design has no factorial table");
    case DesignType::kCentralComposite:
    case DesignType::kBoxBehnken:
    case DesignType::kThreeLevel:
    case DesignType::kGrid: t.surface = surface_design(plan); return t;
  }
  if (t.two_level) t.rows = t.two_level->plan();
  if (plan.design.center_points > 0) {
    for (const PlanFactor& f : plan.factors) {
      if (f.categorical() || f.level_count() != 2) {
        throw std::invalid_argument(fmt::format("{}: center points need numeric two-level factors; factor \"{}\" is not",
                                                plan.source, f.name));
      }
    }
  }
  return t;
}

core::Robot plan_robot(const Plan& plan) {
  if (plan.robot.empty()) return core::preset_robot("cdpr4");  // unused: the plan measures no robot
  core::Robot robot = core::robot_from_spec(plan.robot);
  core::EvaluationOptions ignored;  // model switches in [fixed] go through plan_options
  for (const FixedParameter& f : plan.fixed) {
    const core::Parameter parameter(f.parameter, robot.cable_count());
    try {
      if (f.value) parameter.apply(*f.value, &robot, &ignored);
      else parameter.apply(f.label, &robot, &ignored);
    } catch (const std::invalid_argument& e) {
      throw std::invalid_argument(fmt::format("{}: fixed {}: {}", plan.source, f.parameter, e.what()));
    }
  }
  try {
    core::validate(robot);
  } catch (const std::invalid_argument& e) {
    throw std::invalid_argument(fmt::format("{}: the robot with the [fixed] parameters: {}", plan.source, e.what()));
  }
  return robot;
}

core::EvaluationOptions plan_options(const Plan& plan) {
  core::EvaluationOptions options = plan.options;
  core::Robot scratch = plan.robot.empty() ? core::preset_robot("cdpr4") : core::robot_from_spec(plan.robot);
  for (const FixedParameter& f : plan.fixed) {
    const core::Parameter parameter(f.parameter, scratch.cable_count());
    if (parameter.categorical() && !f.value) parameter.apply(f.label, &scratch, &options);
  }
  return options;
}

void validate_plan(const StudyContext& ctx, const Plan& plan) {
  const core::Robot base = plan_robot(plan);
  for (const PlanFactor& f : plan.factors) {
    if (f.free()) continue;
    core::Parameter parameter(f.parameter, base.cable_count());  // throws with the nearest name
    if (parameter.categorical() != f.categorical()) {
      throw std::invalid_argument(fmt::format("{}: factor \"{}\": parameter {} takes {}", plan.source, f.name, f.parameter,
                                              parameter.categorical() ? "labels: " + fmt::format("{}", fmt::join(parameter.labels(), ", ")) : "numbers"));
    }
  }
  validate_responses(ctx.with_robot(base), plan);
  validate_expectations(plan);
  if (plan.design.sampling()) {
    validate_sampling_plan(plan, base);
  } else {
    const DesignTable design = design_table(plan);
    design_runs(plan, design, base);  // every level applied and validated
  }
  if (!plan.needs_robot()) return;
  validate(ctx.with_robot(base), WorkspaceSettings{plan.rw_spacing, plan.rw_shape, plan.rw_search});
}

namespace {

// The first run of each distinct configuration (a replicate repeats its row).
std::vector<const PlanRun*> distinct_runs(const std::vector<PlanRun>& runs) {
  std::vector<const PlanRun*> out;
  for (const PlanRun& run : runs) {
    if (run.replicate == 0) out.push_back(&run);
  }
  return out;
}

StudyContext run_context(const StudyContext& ctx, const PlanRun& run) {
  StudyContext out = ctx.with_robot(run.robot);
  out.options = run.options;
  return out;
}

std::string run_tag(const PlanRun& run) { return run.centre ? "centre" : fmt::format("run_{}", run.row + 1); }

// RW_max of every distinct run and RW_C, their intersection (§4.1.1), in standard order.
std::vector<Workspace> workspaces(const StudyContext& ctx, const Plan& plan, const std::vector<const PlanRun*>& runs,
                                  std::optional<core::AxisBox>* rw_c) {
  const std::vector<Workspace> out = sharded<Workspace>(ctx, runs.size(), "RW_max of the runs", [&](std::size_t d) {
    return compute_workspace(run_context(ctx, *runs[d]), {plan.rw_spacing, plan.rw_shape, plan.rw_search}, "rw_max_" + run_tag(*runs[d]));
  });
  for (std::size_t d = 0; d < runs.size() && plan.needs_rw_c(); ++d) {
    if (!out[d].rw_max) {
      throw std::invalid_argument(fmt::format("{}: {} ({}) has no feasible box, so RW_C is empty", plan.source,
                                              run_tag(*runs[d]), run_context(ctx, *runs[d]).configuration()));
    }
    *rw_c = rw_c->has_value() ? core::intersect(**rw_c, *out[d].rw_max) : *out[d].rw_max;
  }
  if (*rw_c && !((*rw_c)->volume() > 0.0)) {
    throw std::invalid_argument(fmt::format("{}: the RW_max of the runs do not intersect: RW_C is empty", plan.source));
  }
  return out;
}

void log_values(const StudyContext& ctx, const Plan& plan, const PlanRun& run, const PlanRunValues& values) {
  if (ctx.log) fmt::print(*ctx.log, "{} {} ({}): {}\n", plan.name, run_tag(run), fmt::join(run.levels, ", "), fmt::join(values.values, ", "));
}

void measure_runs(const StudyContext& job, PlanResult* result) {
  const Plan& plan = result->plan;
  const std::vector<const PlanRun*> distinct = distinct_runs(result->runs);
  const StudyContext ctx = share_work(job, distinct.size());
  std::vector<Workspace> ws(distinct.size());
  if (plan.needs_rw_max()) ws = workspaces(ctx, plan, distinct, &result->rw_c);
  const PlanDomain domain{result->rw_c};
  const std::string key = responses_key(plan, result->rw_c);
  const bool alone = !ctx.cluster || ctx.cluster->single();
  const std::vector<PlanRunValues> values = sharded<PlanRunValues>(ctx, distinct.size(), "the runs' responses", [&](std::size_t d) {
    const StudyContext run = run_context(ctx, *distinct[d]);
    const PlanRunValues v = run.stage<PlanRunValues>("values_" + run_tag(*distinct[d]), key, [&] {
      ResponseValues measured =
          measure_responses(run, plan, domain, ws[d], run_tag(*distinct[d]), factor_values(plan, *distinct[d]));
      return PlanRunValues{measured.values, measured.errors, measured.index_solves, ws[d].rw_max};
    });
    if (alone) log_values(ctx, plan, *distinct[d], v);  // as each run ends
    return v;
  });
  for (std::size_t d = 0; d < distinct.size() && !alone; ++d) log_values(ctx, plan, *distinct[d], values[d]);
  for (PlanRun& run : result->runs) {
    const PlanRunValues& v = values[run.centre && !result->design->surface ? distinct.size() - 1 : run.row];
    run.values = v.values;
    run.errors = v.errors;
    run.index_solves = v.index_solves;
    run.rw_max = v.rw_max;
  }
}

}  // namespace

namespace {

PlanResult run_factorial_plan(const StudyContext& ctx, const Plan& plan) {
  PlanResult result = plan_runs(plan);
  measure_runs(ctx, &result);
  for (std::size_t v = 0; v < result.value_names.size(); ++v) result.analyses.push_back(analyse_value(result, v));
  return result;
}

}  // namespace

PlanResult plan_runs(const Plan& plan) {
  PlanResult result{plan, design_table(plan), {}, std::nullopt, {}, {}, {}};
  result.runs = design_runs(plan, *result.design, plan_robot(plan));
  result.value_names = plan.value_names();
  return result;
}

PlanResult run_plan(const StudyContext& ctx, const Plan& plan) {
  validate_plan(ctx, plan);
  PlanResult result = plan.design.sampling() ? run_sampling_plan(ctx, plan) : run_factorial_plan(ctx, plan);
  result.expectations = check_expectations(result);
  return result;
}

}  // namespace cdpr::studies
