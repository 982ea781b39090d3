#pragma once
// The paper's unstated conventions, measured (`cdpr study conventions`): for every
// combination of the choices the paper leaves open, its headline numbers at reduced
// resolution beside the paper's, and their distance to the paper's, ranked.

#include <optional>
#include <string>
#include <vector>

#include "core/three_cable/degm_problem.hpp"
#include "core/workspace/largest_box.hpp"
#include "paper/claims.hpp"
#include "paper/optimum_study.hpp"
#include "studies/study_context.hpp"

namespace cdpr::paper {

/// One combination of the conventions.
struct Convention {
  bool strict = false;  ///< lower tension bound: none, or every tension > 0
  core::TensionCheck tension_check = core::TensionCheck::kSolvedPose;
  core::BoxShape rw_shape = core::BoxShape::kFree;
  double winch_z = 0.0;  ///< height of the winches' exit points, m (the dead length is 5 m - winch_z)
  Locus locus = Locus::kPerRp;

  /// "tension>0, check at solved, RW free, winches at 0 m, locus per_r_p"-style label.
  std::string label() const;
  /// No pushing cable, and the tension limits checked where the platform is.
  bool physically_sound() const;
  /// The robot and feasibility of MODEL.md (§1: winches at the floor; §6: solved pose).
  bool within_contract() const;
};

struct ConventionsSettings {
  studies::IndexSettings index{studies::IndexRule::kGrid, 1000};  ///< of every global index
  double rw_spacing = 0.125;     ///< m, RW_max grids
  studies::RwSearch rw_search = studies::RwSearch::kColumns;  ///< of every RW_max
  int n_map = 8;                 ///< (r_p, h) map resolution
  int n_e = 5;                   ///< values of E
  int plane_n = 41;              ///< Fig. 12 plane grid
  double path_spacing = 0.02;    ///< m, Fig. 10-11 paths
  double volume_spacing = 0.125; ///< m, Fig. 13 cells
  std::vector<double> winch_heights{0.0, 2.5, 4.5};  ///< m
};

/// Every combination, in a fixed order: lower bound x check x shape x winch height x locus.
std::vector<Convention> all_conventions(const ConventionsSettings& settings);

/// A number of the paper's figures and tables, ours beside the paper's (when it gives one).
struct HeadlineNumber {
  std::string name;
  double ours = 0.0;
  std::optional<double> paper;
  /// (ours - paper) / paper, or ours - paper where the paper says 0 (R_V of SR at 0.05 m).
  std::optional<double> difference() const;
};

struct ConventionRow {
  Convention convention;
  std::vector<HeadlineNumber> numbers;
  int smallest_rw_max_test = 0;  ///< the paper's is 6
  double distance = 0.0;         ///< root mean square of the differences
  std::vector<ClaimOutcome> claims;
  std::string failure;  ///< why the plan's studies could not run (e.g. no feasible RW_max), else empty
};

struct ConventionsResult {
  std::vector<ConventionRow> rows;  ///< ranked: smallest distance first
  std::vector<std::string> claims_never_reproduced;
  /// The best row among those that satisfy `keep`, or null.
  const ConventionRow* best(bool (Convention::*keep)() const = nullptr) const;
};

/// @throws std::invalid_argument for a bad setting, before any work.
void validate(const studies::StudyContext& ctx, const ConventionsSettings& settings);

/// Runs every combination (each a stage of ctx's cache: a resumed run skips the finished ones).
ConventionsResult run_conventions(const studies::StudyContext& ctx, const ConventionsSettings& settings);

}  // namespace cdpr::paper
