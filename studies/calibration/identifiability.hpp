#pragma once
// What a set of measurements can tell apart: the singular values of the whitened Jacobian in
// the fit's scaled variables (unit columns at the nominal robot, so that units do not matter,
// while a parameter the estimate stops seeing keeps its small column), and each direction
// it does not see, named by parameter.

#include <Eigen/Core>
#include <string>
#include <vector>

#include "studies/calibration/calibration_parameters.hpp"

namespace cdpr::studies {

/// A direction in parameter space the measurements do not see.
struct ParameterCombination {
  double relative_singular_value = 0.0;
  /// (name, coefficient): moving the first by d and each other by coefficient × d (in their
  /// units per the first's) leaves every predicted pose unchanged, to first order.
  std::vector<std::pair<std::string, double>> terms;
  std::string text;  ///< the same in words
  Eigen::VectorXd direction;  ///< the unit direction, in the scaled variables z
};

struct Identifiability {
  std::vector<double> singular_values;  ///< of the scaled whitened Jacobian, descending
  double condition_number = 0.0;        ///< largest over smallest (inf when one is 0)
  int rank = 0;
  std::vector<ParameterCombination> combinations;  ///< the non-identifiable ones
};

/// Analyses J (whitened residuals per unit of the scaled variables z, theta_j = nominal_j +
/// scale_j z_j). A column of zeros (a parameter no measurement sees) is a combination of its own.
Identifiability analyse_identifiability(const Eigen::MatrixXd& J, const std::vector<double>& scale,
                                        const std::vector<CalibrationParameter>& parameters, double rank_tolerance);

/// Whether each parameter takes part (a component of at least 0.05 of a unit direction) in a
/// non-identifiable combination.
std::vector<bool> identifiable_parameters(const Identifiability& identifiability, int parameters);

}  // namespace cdpr::studies
