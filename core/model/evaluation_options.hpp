#pragma once
// Everything a point's evaluation is given besides the robot: the model's choices and the
// three-cable solver's.

#include "core/model/model_options.hpp"
#include "core/model/solver_options.hpp"

namespace cdpr::core {

struct EvaluationOptions {
  ModelOptions model;
  SolverOptions solver;
};

}  // namespace cdpr::core
