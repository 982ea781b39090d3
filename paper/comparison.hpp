#pragma once
// Our numbers beside the paper's (MODEL.md §7), typed: what summary.json's "paper" entries
// (comparison_output.hpp) and report.md's tables both show, computed once here.

#include <optional>
#include <string>

#include "paper/doe_study.hpp"
#include "paper/optimum_study.hpp"
#include "paper/young_study.hpp"
#include "studies/path/path_study.hpp"
#include "studies/plane/plane_study.hpp"
#include "studies/volume/volume_study.hpp"

namespace cdpr::paper {

/// (ours - paper) / paper, or ours - paper where the paper says 0 (R_V of SR at 0.05 m).
double difference_to_paper(double ours, double paper);

/// One of our numbers beside the paper's.
struct Comparison {
  double ours = 0.0, paper = 0.0;
  std::string source;  ///< where the paper gives it: "paper Fig. 12", "Table 3", ...
  /// Relative, unless the paper says 0.
  bool relative() const { return paper != 0.0; }
  double difference() const { return difference_to_paper(ours, paper); }
};

/// §3.3.1: the length of the paper's path, when the study followed it.
std::optional<Comparison> path_length_beside_paper(const core::Robot& robot, const studies::PathSummary& path);

/// Fig. 12 at z = 2.5 m: the centre and the extreme the paper gives (the other is absent).
struct PlaneBesidePaper {
  std::optional<Comparison> centre_error, min_error, max_error;
};
PlaneBesidePaper plane_beside_paper(const core::Robot& robot, const studies::PlaneSummary& plane);

/// Fig. 13: R_V at one limit, when the paper gives it for the robot.
std::optional<Comparison> rv_beside_paper(const core::Robot& robot, const studies::LimitedVolume& volume);

/// §4.2.1 and Fig. 15.
struct DoeBesidePaper {
  Comparison rw_c_volume, test_1_index, test_7_index;
};
DoeBesidePaper doe_beside_paper(const DoeResult& result);

/// Eq. (17)-(18): the slope of the line the search followed and of either locus, where fitted.
struct LinesBesidePaper {
  std::optional<Comparison> followed, per_r_p, per_h;
};
LinesBesidePaper lines_beside_paper(const JointOptimum& joint);

/// Table 3: the optimum found, and the index where the fitted line meets the field (the
/// paper's method) when that search ran.
struct OptimumBesidePaper {
  Comparison r_p, h, index;
  std::optional<Comparison> line_in_field_index;
};
OptimumBesidePaper optimum_beside_paper(const JointOptimum& joint);

/// Fig. 18, §5.1 and §5.2 (the first crossing, when the curves cross).
struct YoungBesidePaper {
  Comparison nominal, minus, plus, relative_width;
  std::optional<Comparison> crossing;
};
YoungBesidePaper young_beside_paper(const PulleyYoung& pulley);

}  // namespace cdpr::paper
