#pragma once
// `cdpr study paper`: every study of the paper, all figures, and report.md putting each of
// our numbers beside the paper's with the difference. And the runners of the single
// studies of §4-5: compute, test the claims, write.

#include <nlohmann/json.hpp>

#include "paper/doe_study.hpp"
#include "paper/optimum_study.hpp"
#include "paper/section3.hpp"
#include "paper/young_study.hpp"

namespace cdpr::paper {

/// Each runs the study in ctx.out_dir and writes its outputs (summary.json, data, figures).
Section3Result run_and_write_section3(const studies::StudyContext& ctx, const Section3Settings& settings);
DoeResult run_and_write_doe(const studies::StudyContext& ctx, const studies::ExperimentSettings& settings);
OptimumResult run_and_write_optimum(const studies::StudyContext& ctx, const OptimumSettings& settings);
YoungResult run_and_write_young(const studies::StudyContext& ctx, const YoungSettings& settings);

struct PaperStudySettings {
  bool quick = false;  ///< reduced resolution (N = 8000, coarse grids): under a minute
  bool volume_csv = true;  ///< the CSVs of the volume studies' solved cells (most of the output's size)
  studies::VolumeRule volume_rule = studies::VolumeRule::kAdaptive;  ///< of the §3 volumes
  core::BoxShape rw_shape = core::BoxShape::kFree;  ///< of every RW_max
  studies::RwSearch rw_search = studies::RwSearch::kColumns;  ///< of every RW_max
  Locus locus = Locus::kPerH;  ///< the locus of minima the optimum search follows (docs/conventions.md)
  /// The rule of every global index: the fast rule (the paper's grid mean as an integral, within
  /// 0.05 mm of it with 1/114 of its solves, docs/performance.md) unless --index-rule grid, whose
  /// N is the resolution's (250000, or 8000 when quick).
  studies::IndexSettings index{studies::IndexRule::kSurrogate};
  /// The grid rule's N when given (--points); 0: the resolution's.
  std::size_t points = 0;
};

/// The resolution of the paper study (the index, the RW_max grid spacing) and the RW_max shape.
using PaperResolution = studies::ExperimentSettings;
PaperResolution paper_resolution(const PaperStudySettings& settings);

/// The sub-studies' settings at the study's resolution.
Section3Settings section3_settings(const PaperStudySettings& settings);
OptimumSettings optimum_settings(const PaperResolution& resolution, Locus locus = Locus::kPerRp);
/// SR* and DR* from an optimum result, at the resolution.
YoungSettings young_settings(const PaperResolution& resolution, const OptimumResult& optimum);

/// @throws std::invalid_argument when a sub-study's settings are invalid, before any work.
void validate(const studies::StudyContext& ctx, const PaperStudySettings& settings);

/// Runs §3 (section3), §4.1-4.2 (doe), §4.3 (optimum) and §5 (young, on the optima found)
/// in ctx.out_dir/<study>, tests every claim, writes summary.json and report.md.
nlohmann::json run_paper_study(const studies::StudyContext& ctx, const PaperStudySettings& settings);

}  // namespace cdpr::paper
