#include <fmt/format.h>
#include <fmt/ranges.h>

#include <cmath>

#include "studies/plan/expectation_output.hpp"
#include "studies/plan/plan_figures.hpp"
#include "studies/plan/surface_output.hpp"
#include "studies/plan/plan_output.hpp"

namespace cdpr::studies {

namespace {

std::string design_markdown(const PlanResult& r) {
  const Plan& p = r.plan;
  std::string md = fmt::format("Design: {}, {} runs ({} distinct, {} replicate(s), {} centre point(s)), run order from seed {}.\n\n",
                               to_string(p.design.type), r.runs.size(), r.design->rows.run_count(), p.design.replicates,
                               p.design.center_points, p.design.seed);
  if (const auto& two = r.design->two_level) {
    md += fmt::format("Defining relation {}, resolution {}.", two->defining_relation_label(), two->resolution_label());
    if (two->generator_count() > 0) {
      md += " Aliases:\n\n";
      for (const doe::AliasChain& chain : two->alias_chains()) md += "- " + two->alias_chain_label(chain) + "\n";
    }
    md += "\n";
  }
  if (r.rw_c) {
    md += fmt::format("RW_C: [{:.3f}, {:.3f}] x [{:.3f}, {:.3f}] x [{:.3f}, {:.3f}] m, {:.3f} m³.\n\n", r.rw_c->min.x(),
                      r.rw_c->max.x(), r.rw_c->min.y(), r.rw_c->max.y(), r.rw_c->min.z(), r.rw_c->max.z(), r.rw_c->volume());
  }
  return md;
}

std::string runs_markdown(const PlanResult& r) {
  std::string md = "| run order | standard order |";
  std::string rule = "|---|---|";
  for (const PlanFactor& f : r.plan.factors) md += " " + f.name + " |", rule += "---|";
  for (const std::string& v : r.value_names) md += " " + v + " |", rule += "---|";
  md += "\n" + rule + "\n";
  for (const PlanRun& run : r.runs) {
    md += fmt::format("| {} | {}{} |", run.run_order + 1, run.standard_order + 1, run.centre ? " (centre)" : "");
    for (const std::string& level : run.levels) md += " " + level + " |";
    for (double v : run.values) md += fmt::format(" {:.6g} |", v);
    md += "\n";
  }
  return md + "\n";
}

std::string effects_markdown(const ValueAnalysis& a) {
  std::string md = "| effect | value | |\n|---|---|---|\n";
  for (const doe::EffectEstimate& e : a.effects->effects) {
    const char* mark = !a.lenth ? "" : std::abs(e.value) > a.lenth->sme ? "beyond SME" : std::abs(e.value) > a.lenth->me ? "beyond ME" : "";
    md += fmt::format("| {} | {:+.6g} | {} |\n", e.label, e.value, mark);
  }
  if (a.lenth) md += fmt::format("\nLenth: PSE {:.4g}, ME {:.4g}, SME {:.4g}.\n", a.lenth->pse, a.lenth->me, a.lenth->sme);
  return md + "\n";
}

std::string anova_markdown(const doe::FactorialAnova& anova) {
  std::string md = "| term | SS | df | MS | F | p |\n|---|---|---|---|---|---|\n";
  for (const doe::AnovaRow& x : anova.terms) md += anova_row_markdown(x);
  md += anova_row_markdown(anova.residual) + anova_row_markdown(anova.total);
  if (!anova.no_f_test_reason.empty()) md += "\n" + anova.no_f_test_reason + "\n";
  return md + "\n";
}

std::string value_markdown(const Plan& plan, const ValueAnalysis& a) {
  std::string md = fmt::format("## {}\n\n", a.name);
  if (!a.not_analysed.empty()) return md + "Not analysed: " + a.not_analysed + ".\n\n";
  if (a.effects) md += effects_markdown(a);
  if (a.anova) md += "ANOVA (main effects and two-factor interactions):\n\n" + anova_markdown(*a.anova);
  if (a.curvature) md += fmt::format("Curvature (centre mean minus factorial mean): {:+.6g}.\n\n", *a.curvature);
  if (a.surface) {
    md += surface_markdown(plan, *a.surface);
    if (plan.factors.size() >= 2) md += fmt::format("![surface](surface_{}.png)\n\n", file_safe(a.name));
    return md;
  }
  const std::string f = file_safe(a.name);
  if (a.effects) md += fmt::format("![effects](effects_{0}.png) ![half-normal](halfnormal_{0}.png)\n", f);
  md += fmt::format("![main effects](main_{0}.png) ![interactions](interactions_{0}.png)\n\n", f);
  return md;
}

}  // namespace

std::string anova_row_markdown(const doe::AnovaRow& x) {
  return fmt::format("| {} | {:.4g} | {} | {:.4g} | {:.4g} | {:.3g} |\n", x.source, x.sum_of_squares, x.degrees_of_freedom,
                     x.mean_square, x.f_value, x.p_value);
}

std::string plan_report_markdown(const PlanResult& r) {
  std::string md = fmt::format("# Plan {}\n\nFrom `{}` on robot `{}`. {}\n\n", r.plan.name, r.plan.source, r.plan.robot,
                               doe::kEffectDefinition);
  md += design_markdown(r) + runs_markdown(r);
  md += expectations_markdown(r.expectations);
  for (const ValueAnalysis& a : r.analyses) md += value_markdown(r.plan, a);
  return md;
}

}  // namespace cdpr::studies
