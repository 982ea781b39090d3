#pragma once
// The robot and the model options as one canonical JSON text: every field of Robot (the
// robot file's schema) and of EvaluationOptions, each struct's field count checked at compile
// time beside its writer. Checkpoint and stage-cache keys are hashes of this text, and
// summary.json's "model" block is this text, so a field cannot be left out of one and not
// the other.

#include <string>

#include "core/model/evaluation_options.hpp"

namespace cdpr::core {

/// The options as JSON text: {"model": {...}, "solver": {...}}, every field.
std::string options_to_json(const EvaluationOptions& options);

/// {"robot": <robot_to_json>, "options": <options_to_json>} as compact JSON text.
std::string canonical_model(const Robot& robot, const EvaluationOptions& options);

}  // namespace cdpr::core
