#include "studies/plan/plan_analysis.hpp"

#include <fmt/format.h>

#include <cmath>

#include "doe/plackett_burman.hpp"

namespace cdpr::studies {

namespace {

// Runs x replicates of the factorial (non-centre) runs, rows in the design's order.
Eigen::MatrixXd factorial_values(const PlanResult& r, std::size_t value) {
  Eigen::MatrixXd y(static_cast<Eigen::Index>(r.design->rows.run_count()), r.plan.design.replicates);
  for (const PlanRun& run : r.runs) {
    if (!run.centre) y(static_cast<Eigen::Index>(run.row), run.replicate) = run.values[value];
  }
  return y;
}

std::string missing_value(const PlanResult& r, std::size_t value) {
  for (const PlanRun& run : r.runs) {
    if (!std::isfinite(run.values[value])) {
      return fmt::format("run {} (standard order) has no value of {}: no feasible point where it is measured",
                         run.standard_order + 1, r.value_names[value]);
    }
  }
  return "";
}

// Main effects of a screening design as an effect table (one per factor).
doe::EffectTable screening_effects(const PlanResult& r, const Eigen::VectorXd& y) {
  const Eigen::VectorXd main = doe::main_effects(r.design->rows, y);
  doe::EffectTable table;
  table.grand_mean = y.mean();
  for (std::size_t f = 0; f < r.design->factors.size(); ++f) {
    table.effects.push_back({r.design->factors[f].name(), doe::EffectMask{1} << f, main[static_cast<Eigen::Index>(f)]});
  }
  return table;
}

bool complete_factorial(const PlanResult& r) { return r.plan.design.type == DesignType::kFull; }

// The second-order model on every run's coded levels, its canonical analysis, the optimum
// inside the factor box and, for two factors, the line of optima.
SurfaceAnalysis surface_analysis(const PlanResult& r, std::size_t value) {
  const doe::SurfaceDesign& design = *r.design->surface;
  Eigen::MatrixXd coded(static_cast<Eigen::Index>(r.runs.size()), design.coded.cols());
  Eigen::VectorXd y(coded.rows());
  for (std::size_t i = 0; i < r.runs.size(); ++i) {
    coded.row(static_cast<Eigen::Index>(i)) = design.coded.row(static_cast<Eigen::Index>(r.runs[i].row));
    y[static_cast<Eigen::Index>(i)] = r.runs[i].values[value];
  }
  std::vector<std::string> names;
  for (const PlanFactor& f : r.plan.factors) names.push_back(f.name);
  SurfaceAnalysis s{doe::fit_second_order(coded, y, names), {}, {}, std::nullopt};
  s.canonical = doe::canonical_analysis(s.fit);
  const Eigen::VectorXd ones = Eigen::VectorXd::Ones(coded.cols());
  s.optimum = doe::box_optimum(s.fit, r.plan.design.maximise, -ones, ones);
  if (coded.cols() == 2) s.line = doe::line_of_optima(s.fit, r.plan.design.maximise, -1, 1, -1, 1);
  return s;
}

}  // namespace

ValueAnalysis analyse_value(const PlanResult& r, std::size_t value) {
  ValueAnalysis a;
  a.name = r.value_names[value];
  a.not_analysed = missing_value(r, value);
  if (!a.not_analysed.empty()) return a;
  if (r.design->surface) {
    a.surface = surface_analysis(r, value);
    return a;
  }
  const Eigen::MatrixXd y = factorial_values(r, value);
  const Eigen::VectorXd means = y.rowwise().mean();
  if (r.design->two_level) a.effects = doe::yates_effects(*r.design->two_level, means);
  if (r.design->screening) a.effects = screening_effects(r, means);
  if (a.effects && a.effects->effects.size() >= 2) a.lenth = doe::lenth_analysis(a.effects->values());
  const bool multi_level = !r.design->two_level && !r.design->screening;
  if (complete_factorial(r) && (multi_level || r.plan.design.replicates > 1)) a.anova = doe::factorial_anova(r.design->rows, y);
  if (r.plan.design.center_points > 0) {
    double centre = 0.0;
    std::size_t n = 0;
    for (const PlanRun& run : r.runs) {
      if (run.centre) centre += run.values[value], ++n;
    }
    a.curvature = centre / static_cast<double>(n) - y.mean();
  }
  return a;
}

}  // namespace cdpr::studies
