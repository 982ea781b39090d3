#pragma once
// `cdpr study paper`: every study of the paper, all figures, and report.md putting each of
// our numbers beside the paper's with the difference.

#include <nlohmann/json.hpp>

#include "studies/study_context.hpp"

namespace cdpr::studies {

struct PaperStudySettings {
  bool quick = false;  ///< reduced resolution (N = 8000, coarse grids): under a minute
  bool volume_csv = true;  ///< the per-cell CSVs of the volume studies (most of the output's size)
};

/// Runs §3 (section3), §4.1-4.2 (doe), §4.3 (optimum) and §5 (young, on the optima found)
/// in ctx.out_dir, writes summary.json and report.md.
nlohmann::json run_paper_study(const StudyContext& ctx, const PaperStudySettings& settings);

}  // namespace cdpr::studies
