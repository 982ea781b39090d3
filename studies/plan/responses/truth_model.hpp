#pragma once
// The truth of a compensated response (docs/compensation.md): the parameters whose true value
// differs from the model the controller compensates with, each a distribution, drawn as a
// Latin hypercube of `samples` robots. In a plan file, on a compensated_* response:
//
//   truth_samples = 16          # robots drawn (default 16; 1 with no parameter)
//   truth_seed = 1
//   [response.truth]
//   "cable.young_modulus" = { type = "uniform", low = 67.2e9, high = 137.2e9 }
//
// The controller's model is the run's robot; each truth robot is it with the drawn values.

#include <cstdint>
#include <nlohmann/json_fwd.hpp>
#include <string>
#include <vector>

#include "core/three_cable/point_evaluation.hpp"
#include "sensitivity/distribution.hpp"

namespace cdpr::studies {

class Section;
struct ResponseCheck;

struct TruthModel {
  std::vector<std::string> parameters;                  ///< registry names (core/model/parameters.hpp)
  std::vector<sensitivity::Distribution> distributions; ///< one per parameter
  std::size_t samples = 16;
  std::uint64_t seed = 1;

  /// Reads truth, truth_samples and truth_seed of a response (all optional: no truth is the
  /// exact model). @throws std::invalid_argument, located.
  static TruthModel parse(const Section& s);
  /// Every parameter a number of the registry for the plan's robot.
  /// @throws std::invalid_argument "WHAT: truth: ..." naming it.
  void validate(const ResponseCheck& check) const;
  /// The truth robots for a run whose controller uses `model`: one per draw.
  /// @throws std::invalid_argument when a drawn value makes the robot invalid (core::validate).
  std::vector<core::Robot> draws(const core::Robot& model, const core::EvaluationOptions& options) const;
  nlohmann::json to_json() const;
};

}  // namespace cdpr::studies
