#pragma once
// Our numbers beside the paper's (comparison.hpp) in summary.json.

#include <nlohmann/json.hpp>

#include "paper/comparison.hpp"

namespace cdpr::paper {

/// {"ours", "paper", "source", and "relative_difference", or "absolute_difference" where the paper says 0}
nlohmann::json beside_paper(const Comparison& comparison);

}  // namespace cdpr::paper
