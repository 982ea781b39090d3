#include "studies/calibration/identifiability.hpp"

#include <fmt/format.h>

#include <Eigen/SVD>
#include <cmath>
#include <limits>

namespace cdpr::studies {

namespace {

constexpr double kTermShare = 0.05;  // components below this share of a unit direction are not named

std::string per_unit(const std::string& unit, const std::string& lead_unit) {
  if (unit == lead_unit) return unit.empty() ? "" : fmt::format(" ({} per {})", unit, unit);
  return fmt::format(" ({} per {})", unit.empty() ? "1" : unit, lead_unit.empty() ? "1" : lead_unit);
}

ParameterCombination name_combination(const Eigen::VectorXd& v, const std::vector<double>& scale,
                                      const std::vector<CalibrationParameter>& parameters, double relative) {
  Eigen::Index lead = 0;
  v.cwiseAbs().maxCoeff(&lead);
  const auto physical = [&](Eigen::Index j) { return v[j] * scale[static_cast<std::size_t>(j)]; };
  ParameterCombination c{relative, {}, {}, v};
  const CalibrationParameter& first = parameters[static_cast<std::size_t>(lead)];
  c.terms.emplace_back(first.name, 1.0);
  std::string words = fmt::format("{} by d", first.name);
  for (Eigen::Index j = 0; j < v.size(); ++j) {
    if (j == lead || std::abs(v[j]) < kTermShare) continue;
    const CalibrationParameter& p = parameters[static_cast<std::size_t>(j)];
    const double coefficient = physical(j) / physical(lead);
    c.terms.emplace_back(p.name, coefficient);
    words += fmt::format(", {} by {:+.4g} d{}", p.name, coefficient, per_unit(p.unit, first.unit));
  }
  c.text = c.terms.size() == 1
               ? fmt::format("{} changes no predicted pose (relative singular value {:.2g})", first.name, relative)
               : fmt::format("moving {} together leaves every predicted pose unchanged (relative singular value {:.2g})",
                             words, relative);
  return c;
}

}  // namespace

Identifiability analyse_identifiability(const Eigen::MatrixXd& J, const std::vector<double>& scale,
                                        const std::vector<CalibrationParameter>& parameters, double rank_tolerance) {
  const Eigen::Index n = J.cols();
  const Eigen::JacobiSVD<Eigen::MatrixXd> svd(J, Eigen::ComputeFullV);
  Identifiability out;
  out.singular_values.assign(static_cast<std::size_t>(n), 0.0);
  for (Eigen::Index k = 0; k < svd.singularValues().size(); ++k) out.singular_values[static_cast<std::size_t>(k)] = svd.singularValues()[k];
  const double largest = out.singular_values.front();
  const double smallest = out.singular_values.back();
  out.condition_number = smallest > 0.0 ? largest / smallest : std::numeric_limits<double>::infinity();
  for (Eigen::Index k = 0; k < n; ++k) {
    const double relative = largest > 0.0 ? out.singular_values[static_cast<std::size_t>(k)] / largest : 0.0;
    if (relative > rank_tolerance) {
      ++out.rank;
      continue;
    }
    out.combinations.push_back(name_combination(svd.matrixV().col(k), scale, parameters, relative));
  }
  return out;
}

std::vector<bool> identifiable_parameters(const Identifiability& identifiability, int parameters) {
  std::vector<bool> out(static_cast<std::size_t>(parameters), true);
  for (const ParameterCombination& c : identifiability.combinations) {
    for (Eigen::Index j = 0; j < c.direction.size(); ++j) {
      if (std::abs(c.direction[j]) >= kTermShare) out[static_cast<std::size_t>(j)] = false;
    }
  }
  return out;
}

}  // namespace cdpr::studies
