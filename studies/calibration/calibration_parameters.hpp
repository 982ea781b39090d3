#pragma once
// The parameters a calibration identifies (--identify): registry names and patterns with
// [*] for every cable, their nominal values, and the robot at any values of them.

#include <string>
#include <vector>

#include "core/model/parameters.hpp"

namespace cdpr::studies {

struct CalibrationParameter {
  std::string name;  ///< "pulleys[1].x"
  std::string unit;  ///< the registry's
  double nominal = 0.0;
  /// A typical size of the parameter, in its unit: 1 for lengths (m) and unitless ones, the
  /// nominal's magnitude otherwise (E, masses). Sets the derivative steps.
  double scale = 1.0;
};

class CalibrationParameters {
 public:
  /// Expands `identify` (names and patterns, "cable.young_modulus[*]" is every cable's) for
  /// `nominal`. @throws std::invalid_argument for an unknown name (the nearest named), a
  ///         categorical one, a model option, a name given twice, a rigid platform's anchor or
  ///         centre of mass on a point mass, or an empty list.
  CalibrationParameters(const std::vector<std::string>& identify, const core::Robot& nominal,
                        const core::EvaluationOptions& options);

  int size() const { return static_cast<int>(parameters_.size()); }
  const std::vector<CalibrationParameter>& parameters() const { return parameters_; }
  std::vector<double> nominal_values() const;
  /// The nominal robot with every parameter at `values` (validated).
  /// @throws std::invalid_argument when the robot is not valid there.
  core::Robot robot_at(const std::vector<double>& values) const;
  /// The central-difference step of each parameter, in its unit.
  std::vector<double> derivative_steps() const;

 private:
  core::Robot nominal_;
  core::EvaluationOptions options_;
  std::vector<core::Parameter> resolved_;
  std::vector<CalibrationParameter> parameters_;
};

/// "a, b[*] , c" split at commas (a pattern's brackets never hold one), trimmed.
std::vector<std::string> split_identify_list(const std::vector<std::string>& items);

}  // namespace cdpr::studies
