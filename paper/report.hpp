#pragma once
// report.md of `cdpr study paper`: our numbers beside the paper's, with the difference.

#include <string>
#include <vector>

#include "paper/claims.hpp"
#include "studies/experiment/robot_experiment.hpp"

namespace cdpr::paper {

/// What the report is written from: the typed results of one run of the paper study.
struct PaperReportInput {
  const PaperResults& results;             ///< all four studies
  const studies::ExperimentSettings& resolution;  ///< paper_resolution(settings)
  bool quick = false;                      ///< PaperStudySettings::quick
  const std::vector<TestedClaim>& claims;  ///< test_all_claims(results)
  double seconds = 0.0;                    ///< the run time
};

/// Markdown with every study's numbers beside the paper's table (paper_values.hpp); image
/// links are relative to the report's folder.
std::string paper_report_markdown(const PaperReportInput& in);

}  // namespace cdpr::paper
