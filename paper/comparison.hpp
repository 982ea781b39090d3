#pragma once
// Our numbers beside the paper's (MODEL.md §7), with the relative difference.

#include <nlohmann/json.hpp>
#include <string>

namespace cdpr::paper {

/// {"ours": ours, "paper": paper, "relative_difference": (ours - paper) / paper, "source": ...}
nlohmann::json beside_paper(double ours, double paper, const std::string& source);

}  // namespace cdpr::paper
