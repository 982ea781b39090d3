#pragma once
// A response-surface plan's second-order model in summary.json and report.md: coefficients
// with standard errors, R², the ANOVA with lack of fit, the canonical analysis, the optimum
// inside the factor box and the line of optima, in coded and natural units.

#include <nlohmann/json.hpp>
#include <string>

#include "studies/plan/plan_run.hpp"

namespace cdpr::studies {

/// Natural units of a coded point (each factor's centre plus half its range times the level).
Eigen::VectorXd natural_point(const Plan& plan, const Eigen::VectorXd& coded);

/// The line of optima x2 = intercept + slope x1 in natural units (first two factors).
std::pair<double, double> natural_line(const Plan& plan, const doe::LineOfOptima& line);

nlohmann::json surface_json(const Plan& plan, const SurfaceAnalysis& s);
std::string surface_markdown(const Plan& plan, const SurfaceAnalysis& s);

}  // namespace cdpr::studies
