#include "studies/plan/plan_output.hpp"

#include <fmt/format.h>
#include <fmt/os.h>
#include <fmt/ostream.h>
#include <fmt/ranges.h>

#include <cmath>
#include <filesystem>
#include <fstream>

#include "studies/output/json_output.hpp"
#include "studies/plan/expectation_check.hpp"
#include "studies/plan/expectation_output.hpp"
#include "studies/plan/plan_figures.hpp"
#include "studies/plan/surface_output.hpp"
#include "studies/plan/sampling_output.hpp"

namespace cdpr::studies {

namespace {

nlohmann::json level_json(const PlanFactor& f, const std::string& level) {
  return f.categorical() ? nlohmann::json(level) : nlohmann::json(std::stod(level));
}

nlohmann::json design_json(const PlanResult& r) {
  const Plan& p = r.plan;
  nlohmann::json d = {{"type", to_string(p.design.type)}, {"runs", r.runs.size()},
                      {"distinct_runs", r.design->rows.run_count() + (p.design.center_points > 0 ? 1 : 0)},
                      {"replicates", p.design.replicates}, {"center_points", p.design.center_points},
                      {"seed", p.design.seed}};
  if (const auto& surface = r.design->surface) {
    d["distinct_runs"] = surface->coded.rows();
    d["surface"] = surface->name;
    if (surface->alpha > 0.0) d["alpha"] = surface->alpha;
    d["goal"] = p.design.maximise ? "max" : "min";
  }
  if (const auto& two = r.design->two_level) {
    nlohmann::json generators = nlohmann::json::array(), aliases = nlohmann::json::array();
    for (const doe::SignedWord& w : two->generator_words()) generators.push_back(two->effect_label(w.mask));
    for (const doe::AliasChain& chain : two->alias_chains()) aliases.push_back(two->alias_chain_label(chain));
    d["generator_words"] = generators;
    d["defining_relation"] = two->defining_relation_label();
    d["resolution"] = two->resolution_label();
    d["aliases"] = aliases;
  }
  return d;
}

nlohmann::json runs_json(const PlanResult& r) {
  nlohmann::json runs = nlohmann::json::array();
  for (const PlanRun& run : r.runs) {
    nlohmann::json factors = nlohmann::json::object(), responses = nlohmann::json::object();
    for (std::size_t f = 0; f < r.plan.factors.size(); ++f) factors[r.plan.factors[f].name] = level_json(r.plan.factors[f], run.levels[f]);
    nlohmann::json errors = nlohmann::json::object();
    for (std::size_t v = 0; v < r.value_names.size(); ++v) {
      responses[r.value_names[v]] = number_or_null(run.values[v]);
      if (std::isfinite(run.errors[v])) errors[r.value_names[v]] = run.errors[v];
    }
    runs.push_back({{"standard_order", run.standard_order + 1}, {"run_order", run.run_order + 1},
                    {"replicate", run.replicate + 1}, {"centre", run.centre}, {"factors", factors},
                    {"responses", responses}, {"index_error", errors}, {"index_solves", run.index_solves},
                    {"rw_max", box_json(run.rw_max)}});
    if (r.design && r.design->surface) {  // a response surface's runs in coded units too
      nlohmann::json coded = nlohmann::json::object();
      for (std::size_t f = 0; f < r.plan.factors.size(); ++f) {
        coded[r.plan.factors[f].name] = r.design->surface->coded(static_cast<Eigen::Index>(run.row), static_cast<Eigen::Index>(f));
      }
      runs.back()["coded"] = coded;
    }
  }
  return runs;
}

nlohmann::json lenth_json(const ValueAnalysis& a) {
  nlohmann::json beyond_me = nlohmann::json::array(), beyond_sme = nlohmann::json::array();
  for (const doe::EffectEstimate& e : a.effects->effects) {
    if (std::abs(e.value) > a.lenth->me) beyond_me.push_back(e.label);
    if (std::abs(e.value) > a.lenth->sme) beyond_sme.push_back(e.label);
  }
  return {{"pse", a.lenth->pse}, {"me", a.lenth->me}, {"sme", a.lenth->sme}, {"beyond_me", beyond_me}, {"beyond_sme", beyond_sme}};
}

nlohmann::json anova_json(const doe::FactorialAnova& anova) {
  nlohmann::json terms = nlohmann::json::array();
  for (const doe::AnovaRow& row : anova.terms) terms.push_back(anova_row_json(row));
  return {{"terms", terms}, {"residual", anova_row_json(anova.residual)}, {"total", anova_row_json(anova.total)},
          {"note", anova.no_f_test_reason}};
}

void add_analyses(const PlanResult& r, nlohmann::json* out) {
  for (const ValueAnalysis& a : r.analyses) {
    if (!a.not_analysed.empty()) (*out)["not_analysed"][a.name] = a.not_analysed;
    if (a.effects) {
      nlohmann::json effects = nlohmann::json::object();
      for (const doe::EffectEstimate& e : a.effects->effects) effects[e.label] = e.value;
      (*out)["effects"][a.name] = effects;
      (*out)["grand_mean"][a.name] = a.effects->grand_mean;
    }
    if (a.lenth) (*out)["lenth"][a.name] = lenth_json(a);
    if (a.anova) (*out)["anova"][a.name] = anova_json(*a.anova);
    if (a.curvature) (*out)["curvature"][a.name] = *a.curvature;
    if (a.surface) (*out)["response_surface"][a.name] = surface_json(r.plan, *a.surface);
  }
}

}  // namespace

nlohmann::json anova_row_json(const doe::AnovaRow& row) {
  return {{"term", row.source}, {"sum_of_squares", row.sum_of_squares}, {"degrees_of_freedom", row.degrees_of_freedom},
          {"mean_square", number_or_null(row.mean_square)}, {"f", number_or_null(row.f_value)}, {"p", number_or_null(row.p_value)}};
}

nlohmann::json plan_summary_json(const PlanResult& r) {
  nlohmann::json factors = nlohmann::json::array();
  for (const PlanFactor& f : r.plan.factors) {
    nlohmann::json levels = f.categorical() ? nlohmann::json(f.labels) : nlohmann::json(f.levels);
    factors.push_back({{"name", f.name}, {"parameter", f.parameter}, {"levels", levels}});
    if (f.distribution) factors.back()["distribution"] = f.distribution->describe();
  }
  nlohmann::json out = {{"study", "plan"}, {"name", r.plan.name}, {"source", r.plan.source}, {"robot", r.plan.robot},
                        {"design", r.design ? design_json(r) : sampling_design_json(r)}, {"factors", factors},
                        {"responses", r.value_names},
                        {"rw_c", box_json(r.rw_c)}, {"runs", runs_json(r)},
                        {"effect_definition", doe::kEffectDefinition}};
  if (r.design) add_analyses(r, &out);
  else add_sampling_analyses(r, &out);
  if (!r.plan.expectations.empty()) {
    out["expectations"] = expectations_json(r.expectations);
    out["expectations_hold"] = all_hold(r.expectations);
  }
  return out;
}

namespace {

// The values some run gives an estimated error for (the global indices).
std::vector<std::size_t> values_with_error(const PlanResult& r) {
  std::vector<std::size_t> out;
  for (std::size_t v = 0; v < r.value_names.size(); ++v) {
    for (const PlanRun& run : r.runs) {
      if (std::isfinite(run.errors[v])) {
        out.push_back(v);
        break;
      }
    }
  }
  return out;
}

void write_runs_csv(const std::string& path, const PlanResult& r) {
  auto out = fmt::output_file(path);
  out.print("run_order,standard_order,replicate,centre");
  for (const PlanFactor& f : r.plan.factors) out.print(",{}", f.name);
  for (const std::string& name : r.value_names) out.print(",{}", name);
  const std::vector<std::size_t> with_error = values_with_error(r);
  for (std::size_t v : with_error) out.print(",{}_error", r.value_names[v]);
  out.print("\n");
  for (const PlanRun& run : r.runs) {
    out.print("{},{},{},{}", run.run_order + 1, run.standard_order + 1, run.replicate + 1, run.centre ? 1 : 0);
    for (const std::string& level : run.levels) out.print(",{}", level);
    for (double v : run.values) out.print(",{:.10g}", v);
    for (std::size_t v : with_error) out.print(",{:.10g}", run.errors[v]);
    out.print("\n");
  }
}

}  // namespace

void write_plan(const StudyContext& ctx, const PlanResult& r) {
  std::filesystem::create_directories(ctx.out_dir);
  write_runs_csv(ctx.out_dir + "/runs.csv", r);
  write_summary_json(ctx.out_dir, plan_summary_json(r));
  if (r.design) {
    write_plan_figures(ctx.out_dir, r);
    std::ofstream(ctx.out_dir + "/report.md") << plan_report_markdown(r);
  } else {
    write_sampling_figures(ctx.out_dir, r);
    std::ofstream(ctx.out_dir + "/report.md") << sampling_report_markdown(r);
  }
}

}  // namespace cdpr::studies
