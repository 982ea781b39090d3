#pragma once
// What `cdpr study conventions` writes: conventions.csv (one row per combination),
// summary.json (combinations ranked, the best ones, what each choice moves, the claims no
// combination reproduces), report.md and the figure conventions_distance.

#include <nlohmann/json.hpp>

#include "paper/conventions.hpp"

namespace cdpr::paper {

nlohmann::json conventions_summary_json(const ConventionsResult& result, const ConventionsSettings& settings);

/// Markdown: the ranked table, the effect of each choice, the claims never reproduced.
std::string conventions_report_markdown(const ConventionsResult& result, const ConventionsSettings& settings);

void write_conventions(const studies::StudyContext& ctx, const ConventionsResult& result,
                       const ConventionsSettings& settings);

}  // namespace cdpr::paper
