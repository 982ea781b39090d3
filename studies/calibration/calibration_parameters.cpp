#include "studies/calibration/calibration_parameters.hpp"

#include <fmt/format.h>

#include <cmath>
#include <set>
#include <stdexcept>

namespace cdpr::studies {

namespace {

// A pattern's names: "x[*].y" is x[1].y .. x[m].y.
std::vector<std::string> expand(const std::string& pattern, int cables) {
  const std::size_t star = pattern.find("[*]");
  if (star == std::string::npos) return {pattern};
  std::vector<std::string> names;
  for (int i = 1; i <= cables; ++i) {
    names.push_back(pattern.substr(0, star) + fmt::format("[{}]", i) + pattern.substr(star + 3));
  }
  return names;
}

double typical_size(const std::string& unit, double nominal) {
  if (unit == "m" || unit == "rad" || unit.empty() || nominal == 0.0) return 1.0;
  return std::abs(nominal);
}

}  // namespace

std::vector<std::string> split_identify_list(const std::vector<std::string>& items) {
  std::vector<std::string> out;
  for (const std::string& item : items) {
    std::size_t begin = 0;
    while (begin <= item.size()) {
      const std::size_t comma = std::min(item.find(',', begin), item.size());
      std::string name = item.substr(begin, comma - begin);
      name.erase(0, name.find_first_not_of(" \t"));
      name.erase(name.find_last_not_of(" \t") + 1);
      if (!name.empty()) out.push_back(name);
      begin = comma + 1;
    }
  }
  return out;
}

CalibrationParameters::CalibrationParameters(const std::vector<std::string>& identify, const core::Robot& nominal,
                                             const core::EvaluationOptions& options)
    : nominal_(nominal), options_(options) {
  std::set<std::string> seen;
  for (const std::string& pattern : identify) {
    for (const std::string& name : expand(pattern, nominal.cable_count())) {
      core::Parameter p(name, nominal.cable_count());
      if (p.categorical()) throw std::invalid_argument(fmt::format("--identify {}: a categorical parameter cannot be fitted", name));
      if (p.entry().option()) {
        throw std::invalid_argument(fmt::format("--identify {}: a model option, not a parameter of the robot", name));
      }
      if (!seen.insert(name).second) throw std::invalid_argument(fmt::format("--identify: {} is named twice", name));
      const bool platform_geometry = name.rfind("platform.anchors", 0) == 0 || name.rfind("platform.center_of_mass", 0) == 0;
      if (platform_geometry && !nominal.rigid_platform()) {
        throw std::invalid_argument(fmt::format("--identify {}: robot \"{}\" has a point-mass platform (no anchors); a rigid "
                                                "platform's geometry cannot be fitted on it", name, nominal.name));
      }
      const double value = p.value(nominal, options);
      parameters_.push_back({name, p.entry().unit, value, typical_size(p.entry().unit, value)});
      resolved_.push_back(std::move(p));
    }
  }
  if (parameters_.empty()) throw std::invalid_argument("--identify: no parameter named");
}

std::vector<double> CalibrationParameters::nominal_values() const {
  std::vector<double> values;
  for (const CalibrationParameter& p : parameters_) values.push_back(p.nominal);
  return values;
}

core::Robot CalibrationParameters::robot_at(const std::vector<double>& values) const {
  core::Robot robot = nominal_;
  core::EvaluationOptions options = options_;
  for (std::size_t j = 0; j < resolved_.size(); ++j) resolved_[j].apply(values[j], &robot, &options);
  core::validate(robot);
  return robot;
}

std::vector<double> CalibrationParameters::derivative_steps() const {
  // Central differences of the equilibrium equations: 1e-4 of the typical size keeps the
  // truncation (~1e-8 relative) and the round-off of the cable lengths (~1e-11) far below the
  // identifiability threshold.
  std::vector<double> steps;
  for (const CalibrationParameter& p : parameters_) steps.push_back(1e-4 * p.scale);
  return steps;
}

}  // namespace cdpr::studies
