#include "studies/plan/surface_output.hpp"

#include <fmt/format.h>
#include <fmt/ranges.h>

#include "studies/output/json_output.hpp"
#include "studies/plan/plan_output.hpp"

namespace cdpr::studies {

namespace {

double centre(const PlanFactor& f) { return 0.5 * (f.levels[0] + f.levels[1]); }
double half_range(const PlanFactor& f) { return 0.5 * (f.levels[1] - f.levels[0]); }

nlohmann::json point_json(const Plan& plan, const Eigen::VectorXd& coded) {
  const Eigen::VectorXd natural = natural_point(plan, coded);
  nlohmann::json c = nlohmann::json::object(), n = nlohmann::json::object();
  for (std::size_t f = 0; f < plan.factors.size(); ++f) {
    c[plan.factors[f].name] = number_or_null(coded[static_cast<Eigen::Index>(f)]);
    n[plan.factors[f].name] = number_or_null(natural[static_cast<Eigen::Index>(f)]);
  }
  return {{"coded", c}, {"natural", n}};
}

nlohmann::json canonical_json(const Plan& plan, const doe::CanonicalAnalysis& c) {
  nlohmann::json vectors = nlohmann::json::array();
  for (Eigen::Index j = 0; j < c.eigenvectors.cols(); ++j) {
    vectors.push_back(std::vector<double>(c.eigenvectors.col(j).data(), c.eigenvectors.col(j).data() + c.eigenvectors.rows()));
  }
  return {{"kind", doe::to_string(c.kind)}, {"stationary_point", point_json(plan, c.stationary_point)},
          {"stationary_value", number_or_null(c.stationary_value)},
          {"eigenvalues", std::vector<double>(c.eigenvalues.data(), c.eigenvalues.data() + c.eigenvalues.size())},
          {"eigenvectors", vectors}};
}

}  // namespace

Eigen::VectorXd natural_point(const Plan& plan, const Eigen::VectorXd& coded) {
  Eigen::VectorXd x(coded.size());
  for (Eigen::Index f = 0; f < coded.size(); ++f) x[f] = natural_level(plan.factors[static_cast<std::size_t>(f)], coded[f]);
  return x;
}

std::pair<double, double> natural_line(const Plan& plan, const doe::LineOfOptima& line) {
  const PlanFactor &a = plan.factors[0], &b = plan.factors[1];
  const double slope = line.slope * half_range(b) / half_range(a);
  return {centre(b) + half_range(b) * line.intercept - slope * centre(a), slope};
}

nlohmann::json surface_json(const Plan& plan, const SurfaceAnalysis& s) {
  nlohmann::json terms = nlohmann::json::array();
  for (std::size_t j = 0; j < s.fit.terms.size(); ++j) {
    const auto i = static_cast<Eigen::Index>(j);
    terms.push_back({{"term", s.fit.terms[j]}, {"coefficient", s.fit.coefficients[i]},
                     {"standard_error", number_or_null(s.fit.standard_errors[i])}});
  }
  nlohmann::json out = {
      {"units", "coded: -1 and +1 at each factor's two levels"}, {"terms", terms},
      {"r_squared", number_or_null(s.fit.r_squared)}, {"adjusted_r_squared", number_or_null(s.fit.adjusted_r_squared)},
      {"sigma", number_or_null(s.fit.sigma)},
      {"anova", {anova_row_json(s.fit.regression), anova_row_json(s.fit.lack_of_fit), anova_row_json(s.fit.pure_error),
                 anova_row_json(s.fit.residual), anova_row_json(s.fit.total)}},
      {"canonical", canonical_json(plan, s.canonical)},
      {"optimum", {{"goal", plan.design.maximise ? "max" : "min"}, {"at", point_json(plan, s.optimum.x)},
                   {"value", s.optimum.value}, {"interior", s.optimum.interior}}},
      {"residuals", std::vector<double>(s.fit.residuals.data(), s.fit.residuals.data() + s.fit.residuals.size())}};
  if (s.line) {
    const auto [intercept, slope] = natural_line(plan, *s.line);
    out["line_of_optima"] = {{"of", plan.factors[1].name}, {"against", plan.factors[0].name}, {"slope", slope},
                             {"intercept", intercept}, {"coded_slope", s.line->slope}, {"coded_intercept", s.line->intercept}};
  }
  return out;
}

std::string surface_markdown(const Plan& plan, const SurfaceAnalysis& s) {
  std::string md = "Second-order model (coded units: -1 and +1 at each factor's two levels):\n\n| term | coefficient | standard error |\n|---|---|---|\n";
  for (std::size_t j = 0; j < s.fit.terms.size(); ++j) {
    const auto i = static_cast<Eigen::Index>(j);
    md += fmt::format("| {} | {:.6g} | {:.3g} |\n", s.fit.terms[j], s.fit.coefficients[i], s.fit.standard_errors[i]);
  }
  md += fmt::format("\nR² = {:.4f}, adjusted R² = {:.4f}, residual σ = {:.3g}.\n\n| source | SS | df | MS | F | p |\n|---|---|---|---|---|---|\n",
                    s.fit.r_squared, s.fit.adjusted_r_squared, s.fit.sigma);
  for (const doe::AnovaRow* r : {&s.fit.regression, &s.fit.lack_of_fit, &s.fit.pure_error, &s.fit.residual, &s.fit.total}) {
    md += anova_row_markdown(*r);
  }
  const Eigen::VectorXd xs = natural_point(plan, s.canonical.stationary_point), xo = natural_point(plan, s.optimum.x);
  md += fmt::format("\nCanonical analysis: a {} at {} (natural units), fitted {:.6g}; eigenvalues {:.4g}.\n\n",
                    doe::to_string(s.canonical.kind), fmt::join(xs, ", "), s.canonical.stationary_value,
                    fmt::join(s.canonical.eigenvalues, ", "));
  std::vector<std::string> names;
  for (const PlanFactor& f : plan.factors) names.push_back(f.name);
  md += fmt::format("Optimum ({}) inside the factor box: ({}) = ({}), fitted {:.6g}{}.\n\n",
                    plan.design.maximise ? "largest" : "smallest", fmt::join(names, ", "), fmt::join(xo, ", "), s.optimum.value,
                    s.optimum.interior ? " (the stationary point)" : " (on the box's boundary)");
  if (s.line) {
    const auto [intercept, slope] = natural_line(plan, *s.line);
    md += fmt::format("Line of optima: {} = {:.6g} + {:.6g} {}.\n\n", plan.factors[1].name, intercept, slope, plan.factors[0].name);
  }
  return md;
}

}  // namespace cdpr::studies
