#pragma once
// Our numbers beside the paper's (MODEL.md §7), with the relative difference.

#include <nlohmann/json.hpp>
#include <string>

namespace cdpr::studies {

/// {"ours": ours, "paper": paper, "relative_difference": (ours - paper) / paper, "source": ...}
nlohmann::json beside_paper(double ours, double paper, const std::string& source);

/// {"check": name, "holds": holds, "detail": detail}: one of the paper's claims, tested.
nlohmann::json paper_check(const std::string& name, bool holds, const std::string& detail);

/// "0.0912 (paper 0.09, +1.3 %)" for human-readable summaries.
std::string format_beside_paper(double ours, double paper, const std::string& unit = "");

}  // namespace cdpr::studies
