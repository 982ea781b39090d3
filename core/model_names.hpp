#pragma once
// The model switches as a user names them (the command line's flags, the Python keywords),
// turned into EvaluationOptions in one place.

#include <string>

#include "core/point_evaluation.hpp"

namespace cdpr::core {

struct ModelNames {
  std::string cables = "best3";        ///< best3 | all
  std::string tension_at = "solved";   ///< solved | desired
  std::string solver = "newton";       ///< newton | paper
  bool strict = false;
  bool exact_dr = false;
  bool rigid = false;
};

/// @throws std::invalid_argument naming a switch's value and its choices.
EvaluationOptions evaluation_options(const ModelNames& names);

}  // namespace cdpr::core
