#include "studies/plan/sampling_run.hpp"

#include <fmt/format.h>
#include <fmt/ostream.h>
#include <fmt/ranges.h>

#include <cmath>
#include <nlohmann/json.hpp>

#include "engine/hash.hpp"
#include "sensitivity/unit_designs.hpp"
#include "studies/plan/plan_codec.hpp"
#include "studies/plan/plan_responses.hpp"
#include "studies/sharded_stages.hpp"
#include "studies/workspace/workspace_study.hpp"

namespace cdpr::studies {

SamplingDesign sampling_design(const Plan& plan) {
  const int d = static_cast<int>(plan.factors.size());
  SamplingDesign out;
  switch (plan.design.type) {
    case DesignType::kSobol:
      out.saltelli = sensitivity::saltelli_design(plan.design.samples, d);
      out.unit = out.saltelli->points();
      break;
    case DesignType::kMorris:
      out.morris = sensitivity::morris_design(d, static_cast<int>(plan.design.samples), plan.design.levels, plan.design.seed);
      out.unit = out.morris->points;
      break;
    case DesignType::kLatinHypercube:
      out.unit = sensitivity::latin_hypercube_points(plan.design.samples, d, plan.design.seed);
      break;
    case DesignType::kFull:
    case DesignType::kFractional:
    case DesignType::kPlackettBurman:
    case DesignType::kCentralComposite:
    case DesignType::kBoxBehnken:
    case DesignType::kThreeLevel:
    case DesignType::kGrid: throw std::logic_error("sampling_design: not a sampling design");
  }
  return out;
}

void validate_sampling_plan(const Plan& plan, const core::Robot& base) {
  for (const PlanResponse& r : plan.responses) {
    if (r.needs().rw_c) {
      throw std::invalid_argument(fmt::format("{}: response \"{}\": region = \"rw_c\" needs every run's RW_max; a {} "
                                              "design takes a box region", plan.source, r.name, to_string(plan.design.type)));
    }
  }
  try {
    if (plan.design.type == DesignType::kSobol) sensitivity::saltelli_design(2, static_cast<int>(plan.factors.size()));
    if (plan.design.type == DesignType::kMorris) {
      sensitivity::morris_design(static_cast<int>(plan.factors.size()), static_cast<int>(plan.design.samples), plan.design.levels, 0);
    }
  } catch (const std::invalid_argument& e) {
    throw std::invalid_argument(fmt::format("{}: design: {}", plan.source, e.what()));
  }
  for (const PlanFactor& f : plan.factors) {
    if (f.free()) continue;
    for (double u : {0.0, 0.5, 1.0}) {
      PlanRun run;
      for (const PlanFactor& g : plan.factors) {
        const double value = g.distribution->quantile(&g == &f ? u : 0.5);
        run.levels.push_back(fmt::format("{}", value));
      }
      try {
        configure_run(plan, base, &run);
      } catch (const std::invalid_argument& e) {
        throw std::invalid_argument(fmt::format("{} (distribution {} of factor \"{}\")", e.what(), f.distribution->describe(), f.name));
      }
    }
  }
}

namespace {

std::vector<PlanRun> sampling_runs(const Plan& plan, const SamplingDesign& design, const core::Robot& base) {
  std::vector<PlanRun> runs(static_cast<std::size_t>(design.unit.rows()));
  for (std::size_t i = 0; i < runs.size(); ++i) {
    PlanRun& run = runs[i];
    run.standard_order = run.run_order = run.row = i;
    for (std::size_t f = 0; f < plan.factors.size(); ++f) {
      // The shortest text that reads back to the same double: the run is its text.
      const double u = design.unit(static_cast<Eigen::Index>(i), static_cast<Eigen::Index>(f));
      run.levels.push_back(fmt::format("{}", plan.factors[f].distribution->quantile(u)));
    }
    if (plan.needs_robot()) configure_run(plan, base, &run);
  }
  return runs;
}

// One run measured without stages or checkpoints of its own: the batch is the stage (a
// checkpoint per run would write more than it saves).
PlanRunValues measure_run(const StudyContext& ctx, const Plan& plan, const PlanRun& run) {
  StudyContext c = ctx.with_robot(run.robot);
  c.options = run.options;
  c.stages = nullptr;
  c.log = nullptr;
  c.out_dir.clear();
  const std::string tag = fmt::format("run_{}", run.row + 1);
  Workspace ws;
  if (plan.needs_rw_max()) ws = compute_workspace(c, {plan.rw_spacing, plan.rw_shape, plan.rw_search}, "rw_max_" + tag);
  const ResponseValues m = measure_responses(c, plan, PlanDomain{}, ws, tag, factor_values(plan, run));
  return {m.values, m.errors, m.index_solves, ws.rw_max};
}

// The runs this rank owns (every run in one process), measured in batches of
// kSamplingBatchRuns, each batch a stage named by the runs it holds; then every run's values
// gathered on every rank.
void measure_batches(const StudyContext& job, PlanResult* result) {
  const Plan& plan = result->plan;
  const std::string key = responses_key(plan, std::nullopt);
  std::vector<PlanRun>& runs = result->runs;
  const StudyContext ctx = share_work(job, runs.size());
  const std::vector<std::size_t> mine = owned_items(ctx, runs.size());
  const std::string every = ctx.cluster && !ctx.cluster->single() ? fmt::format("_every_{}", ctx.cluster->size()) : "";
  std::vector<PlanRunValues> measured;
  for (std::size_t first = 0; first < mine.size(); first += kSamplingBatchRuns) {
    const std::size_t last = std::min(first + kSamplingBatchRuns, mine.size());
    std::string levels;
    for (std::size_t i = first; i < last; ++i) levels += fmt::format("{}|", fmt::join(runs[mine[i]].levels, ","));
    const std::string batch_key = fmt::format("{} levels {:016x}", key, engine::fnv1a(levels.data(), levels.size()));
    const StudyContext batch = plan.needs_robot() ? ctx.with_robot(runs[mine[first]].robot) : ctx;
    const std::string name = fmt::format("values_runs_{}_{}{}", mine[first] + 1, mine[last - 1] + 1, every);
    const PlanBatchValues values = batch.stage<PlanBatchValues>(name, batch_key, [&] {
      PlanBatchValues b;
      for (std::size_t i = first; i < last; ++i) b.runs.push_back(measure_run(ctx, plan, runs[mine[i]]));
      return b;
    });
    measured.insert(measured.end(), values.runs.begin(), values.runs.end());
    if (ctx.log) {
      fmt::print(*ctx.log, "{}: runs {}-{}{} of {} measured\n", plan.name, mine[first] + 1, mine[last - 1] + 1,
                 every.empty() ? "" : fmt::format(" (this rank's share: one run in {})", ctx.cluster->size()), runs.size());
    }
  }
  const std::vector<PlanRunValues> all = gather_owned(ctx, runs.size(), "the runs' responses", std::move(measured));
  for (std::size_t i = 0; i < runs.size(); ++i) {
    runs[i].values = all[i].values;
    runs[i].errors = all[i].errors;
    runs[i].index_solves = all[i].index_solves;
    runs[i].rw_max = all[i].rw_max;
  }
}

ValueAnalysis analyse_sampling_value(const PlanResult& r, const SamplingDesign& design, std::size_t value) {
  ValueAnalysis a;
  a.name = r.value_names[value];
  Eigen::VectorXd y(static_cast<Eigen::Index>(r.runs.size()));
  for (std::size_t i = 0; i < r.runs.size(); ++i) {
    y[static_cast<Eigen::Index>(i)] = r.runs[i].values[value];
    if (!std::isfinite(r.runs[i].values[value]) && a.not_analysed.empty()) {
      a.not_analysed = fmt::format("run {} ({}) has no value (no feasible point)", i + 1, fmt::join(r.runs[i].levels, ", "));
    }
  }
  if (!a.not_analysed.empty()) return a;
  // The distribution of the response: over A for Sobol' (its rows are a sample of the
  // inputs; the AB_i rows repeat A's), over every run otherwise.
  const Eigen::Index sample = design.saltelli ? static_cast<Eigen::Index>(design.saltelli->n) : y.size();
  a.statistics = sensitivity::sample_statistics(std::vector<double>(y.data(), y.data() + sample));
  try {
    if (design.saltelli) a.sobol = sensitivity::sobol_indices(*design.saltelli, y, {r.plan.design.bootstrap, 0.95, r.plan.design.seed});
    if (design.morris) a.morris = sensitivity::morris_indices(*design.morris, y);
  } catch (const std::invalid_argument& e) {
    a.not_analysed = e.what();  // e.g. a response that does not vary
  }
  return a;
}

}  // namespace

PlanResult run_sampling_plan(const StudyContext& ctx, const Plan& plan) {
  const SamplingDesign design = sampling_design(plan);
  PlanResult result{plan, std::nullopt, {}, std::nullopt, {}, {}, {}};
  result.runs = sampling_runs(plan, design, plan_robot(plan));
  result.value_names = plan.value_names();
  measure_batches(ctx, &result);
  for (std::size_t v = 0; v < result.value_names.size(); ++v) result.analyses.push_back(analyse_sampling_value(result, design, v));
  return result;
}

}  // namespace cdpr::studies
