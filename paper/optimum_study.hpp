#pragma once
// §4.3, Fig. 17, Table 3: the global index over (r_p, h) in the triangle h >= r_p for SR and
// DR pulleys on CDPR4, over the RW_C of the paper's plan; the line through the origin fitted
// to the locus of minima (D_SR, D_DR) and the optimum pulley inside the plan's field. The
// same map runs on another robot (OptimumProblem: `cdpr study cogiro`).

#include <functional>
#include <limits>
#include <optional>
#include <string>
#include <vector>

#include "core/workspace/largest_box.hpp"
#include "paper/paper_values.hpp"
#include "sensitivity/line_fit.hpp"
#include "sensitivity/minima_locus.hpp"
#include "sensitivity/sweep.hpp"
#include "studies/evaluation/status_counts.hpp"
#include "studies/experiment/robot_experiment.hpp"
#include "studies/workspace/workspace_study.hpp"
#include "studies/index/index_settings.hpp"
#include "studies/study_context.hpp"

namespace cdpr::paper {

/// The two loci of minima of the same valley: for each r_p the best h (the paper's reading
/// of Fig. 17), or for each h the best r_p.
enum class Locus { kPerRp, kPerH };

inline constexpr auto kLocusNames = core::enum_names(std::pair{Locus::kPerRp, "per_r_p"}, std::pair{Locus::kPerH, "per_h"});
static_assert(kLocusNames.complete(), "name every Locus in kLocusNames");

/// "per_r_p" or "per_h".
inline std::string to_string(Locus locus) { return kLocusNames.name(locus); }
/// @throws std::invalid_argument for another name.
inline Locus parse_locus(const std::string& text) { return core::parse_enum(kLocusNames, text, "locus"); }

struct OptimumSettings {
  studies::IndexSettings index;  ///< of every global index (a grid of N = 250000 by default)
  studies::WorkspaceSettings rw_max;  ///< for the RW_C of the plan
  int n_rp = 12, n_h = 12;      ///< map resolution
  /// The map spans r_p and h from 5 mm to the plan's high levels (Fig. 17's axes), m.
  double rp_min = 0.005, rp_max = table().r_p_high;
  double h_min = 0.005, h_max = table().h_high;
  bool refine = true;  ///< golden-section search for the optimum along the fitted line in the field
  Locus locus = Locus::kPerRp;  ///< the line the search follows and `slope` reports
};

/// One global index evaluated for the map or the search, with what it left out.
struct EvaluatedCell {
  double r_p = 0.0, h = 0.0;
  double index = 0.0;  ///< m, NaN when no point was feasible
  double error = 0.0;  ///< m, the rule's estimate
  /// rad, a rigid platform's orientation index and its estimated error (NaN for a point mass).
  double orientation_index = std::numeric_limits<double>::quiet_NaN();
  double orientation_error = std::numeric_limits<double>::quiet_NaN();
  std::size_t solves = 0;
  std::size_t excluded = 0;  ///< nodes
  studies::StatusCounts counts;
};

/// A candidate optimum: the best grid node of the field, or the best point of a search.
struct OptimumCandidate {
  std::string label;  ///< "grid", "on_line", "on_edge_h_100", "on_edge_rp_35"
  double r_p = 0.0, h = 0.0, index = 0.0;
  std::optional<bool> on_field_boundary;  ///< for the searches
};

/// A locus of minima of the map and the line h = slope r_p through its interior points.
struct MinimaLine {
  sensitivity::MinimaLocus locus;
  std::vector<double> rp_interior, h_interior;  ///< minima not on the map's boundary
  std::optional<sensitivity::OriginLineFit> line;  ///< from >= 2 interior minima
};

struct JointOptimum {
  core::Joint joint = core::Joint::kSR;
  sensitivity::Map2D map;
  /// The valley is long and flat: for each r_p the best h, and for each h the best r_p, are
  /// two different loci.
  MinimaLine per_r_p, per_h;
  Locus locus = Locus::kPerRp;                     ///< the one the optimum search followed
  std::optional<sensitivity::OriginLineFit> line;  ///< that locus's line
  std::vector<OptimumCandidate> candidates;  ///< in the order they were found
  OptimumCandidate best;                     ///< the smallest index among them
  std::vector<EvaluatedCell> evaluated;      ///< every index, in evaluation order
  std::size_t excluded_points = 0;
  /// A rigid platform's orientation index over the same cells, its loci of minima and its
  /// best node in the field (absent for a point mass).
  struct Orientation {
    sensitivity::Map2D map;
    MinimaLine per_r_p, per_h;
    std::optional<OptimumCandidate> best;
  };
  std::optional<Orientation> orientation;
};

/// What the map runs on: the robot of each pulley design, and the plan whose RW_C is the box
/// of every index (the plan's levels are the field of study of the search).
struct OptimumProblem {
  std::string robot_name = "CDPR4";  ///< in messages
  /// The robot with `pulley` on every cable. @throws std::invalid_argument for a bad pulley.
  std::function<core::Robot(const core::PulleyDesign& pulley)> robot;
  studies::RobotExperiment experiment;  ///< the plan, on the same robots
  std::optional<core::AxisBox> rw_c;    ///< the plan's RW_C when already known (else searched)
  std::vector<core::Joint> joints{core::Joint::kSR, core::Joint::kDR};
};

/// The paper's problem: CDPR4 with the settings of `base` (paper_cdpr4) and the paper's plan.
OptimumProblem paper_optimum_problem(const core::Robot& base);

struct OptimumResult {
  core::AxisBox rw_c;
  studies::IndexSettings index;
  bool every_cable = false;  ///< the equilibrium holds every cable (index_settings_json)
  std::vector<JointOptimum> joints;  ///< SR, DR
  const JointOptimum& of(core::Joint joint) const;
};

/// @throws std::invalid_argument for a map smaller than 3 x 3 or bad index settings.
void validate(const studies::StudyContext& ctx, const OptimumSettings& settings);

/// Computes the maps, lines and optima of every joint of `problem` over its plan's RW_C.
/// @throws std::invalid_argument as validate, or when a joint has no finite index in the field.
OptimumResult run_optimum(const studies::StudyContext& ctx, const OptimumProblem& problem,
                          const OptimumSettings& settings);

/// The paper's: run_optimum(ctx, paper_optimum_problem(ctx.robot), settings), SR and DR on CDPR4.
OptimumResult run_optimum(const studies::StudyContext& ctx, const OptimumSettings& settings);

}  // namespace cdpr::paper
