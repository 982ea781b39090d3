#pragma once
// The paper's studies as commands (`cdpr study NAME`, `cdpr check`), for app/'s registry.

#include <memory>

#include "core/workspace/largest_box.hpp"
#include "paper/optimum_study.hpp"
#include "studies/index/index_settings.hpp"
#include "studies/study.hpp"
#include "studies/workspace/workspace_study.hpp"

namespace cdpr::paper {

std::unique_ptr<studies::Study> make_section3_study();
std::unique_ptr<studies::Study> make_redundancy_study();
std::unique_ptr<studies::Study> make_compensation_study();
std::unique_ptr<studies::Study> make_doe_study();
std::unique_ptr<studies::Study> make_optimum_study();
std::unique_ptr<studies::Study> make_young_study();
std::unique_ptr<studies::Study> make_paper_study();
std::unique_ptr<studies::Study> make_check_study();
std::unique_ptr<studies::Study> make_conventions_study();
std::unique_ptr<studies::Study> make_cogiro_study();
std::unique_ptr<studies::Study> make_robots_study();

/// The model flags the studies of §4-5 set themselves (the plan fixes robot and pulleys), and why.
const std::vector<std::string>& plan_fixed_flags();
std::string plan_fixed_reason();

/// --index-rule, --points, --index-cells and --index-samples of every global index.
std::vector<studies::StudyOption> index_rule_options(studies::IndexSettings* index);
/// Those, --rw-spacing, --rw-shape and --rw-search: the options of the studies on the plan's RW_C.
std::vector<studies::StudyOption> index_options(studies::IndexSettings* index, studies::WorkspaceSettings* rw_max);

/// The conventions `cdpr study paper` and `cdpr check` start from: a positive lower tension
/// bound (docs/conventions.md).
core::ModelOptions paper_model_defaults();

/// --locus bound to `locus`.
studies::StudyOption locus_option(Locus* locus);

/// --rw-shape (or another flag name) bound to `shape`.
studies::StudyOption shape_option(const std::string& flag, core::BoxShape* shape);

}  // namespace cdpr::paper
