#pragma once
// report.md of `cdpr study paper`: our numbers beside the paper's, with the difference.

#include <nlohmann/json.hpp>
#include <string>

namespace cdpr::paper {

/// Markdown from the summaries of the sub-studies (keys section3, doe, optimum, young,
/// claims, settings); image links are relative to the report's folder.
std::string paper_report_markdown(const nlohmann::json& summary);

}  // namespace cdpr::paper
