#pragma once
// A designed experiment on robots, as a plan file describes it (`cdpr run PLAN.toml`) or as
// C++ builds it: the robot and model, the design, the factors (any robot or model
// parameter), and the responses measured on every run.

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "core/support/enum_names.hpp"
#include "core/workspace/largest_box.hpp"
#include "core/three_cable/point_evaluation.hpp"
#include "core/workspace/workspace.hpp"
#include "sensitivity/distribution.hpp"
#include "studies/index/index_settings.hpp"
#include "studies/plan/plan_expectation.hpp"
#include "studies/plan/plan_response.hpp"
#include "studies/workspace/rw_search.hpp"

namespace cdpr::studies {

/// One factor: a named parameter of the robot or model (or, without one, a free variable of
/// the expressions) and its levels (numbers, or labels for a categorical parameter such as
/// pulley.joint) or, in a sampling design, its distribution.
struct PlanFactor {
  std::string name;       ///< as the effects label it ("J", "h", ...)
  std::string parameter;  ///< e.g. "pulley.lever_arm", "cable.young_modulus[2]" (see core/model/parameters.hpp); "" = free
  std::vector<double> levels;       ///< numeric levels, or empty
  std::vector<std::string> labels;  ///< categorical levels, or empty
  std::optional<sensitivity::Distribution> distribution;  ///< sampling designs
  bool categorical() const { return !labels.empty(); }
  bool free() const { return parameter.empty(); }
  std::size_t level_count() const { return categorical() ? labels.size() : levels.size(); }
};

enum class DesignType {
  kFull,            ///< every level combination (two-level or mixed-level)
  kFractional,      ///< a regular 2^(k-p) fraction from generators or a resolution
  kPlackettBurman,  ///< a Plackett-Burman screening design (12, 20 or 24 runs)
  kSobol,           ///< the Saltelli design for Sobol' indices: samples (d + 2) runs
  kMorris,          ///< Morris trajectories: samples (d + 1) runs
  kLatinHypercube,  ///< a Latin hypercube of `samples` runs: the responses' distributions
  kCentralComposite,  ///< response surface: corners, axial points at +-alpha, centre points
  kBoxBehnken,        ///< response surface: every pair of factors at its corners, the others centred
  kThreeLevel,        ///< response surface: the three-level full factorial 3^k
  kGrid,              ///< response surface: `levels` evenly spaced levels per factor
};

/// The designs' names in plan files: design.type = "full", "fractional", "plackett_burman",
/// "sobol", "morris", "lhs", "ccd", "box_behnken", "three_level", "grid".
inline constexpr auto kDesignTypes = core::enum_names(
    std::pair{DesignType::kFull, "full"}, std::pair{DesignType::kFractional, "fractional"},
    std::pair{DesignType::kPlackettBurman, "plackett_burman"}, std::pair{DesignType::kSobol, "sobol"},
    std::pair{DesignType::kMorris, "morris"}, std::pair{DesignType::kLatinHypercube, "lhs"},
    std::pair{DesignType::kCentralComposite, "ccd"}, std::pair{DesignType::kBoxBehnken, "box_behnken"},
    std::pair{DesignType::kThreeLevel, "three_level"}, std::pair{DesignType::kGrid, "grid"});
static_assert(kDesignTypes.complete(), "kDesignTypes: name every DesignType, in order");

/// Its name in kDesignTypes.
std::string to_string(DesignType type);

/// Largest `samples` of a sampling design (a Sobol' design of d factors runs (d + 2) times it).
constexpr std::size_t kMaxPlanSamples = 1 << 20;

struct PlanDesign {
  DesignType type = DesignType::kFull;
  std::vector<std::string> generators;  ///< fractional: "D=ABC" (factor names), or
  std::optional<int> resolution;        ///< fractional: the minimum aberration plan of this resolution
  int replicates = 1;
  int center_points = 0;   ///< runs at the centre of numeric two-level factors
  std::uint64_t seed = 1;  ///< of the run order; of the points of morris and lhs, and of the bootstrap
  std::size_t samples = 0;      ///< sobol: N; morris: trajectories; lhs: runs
  int levels = 4;               ///< morris: grid levels (even)
  std::size_t bootstrap = 1000;  ///< sobol: resamples of the intervals
  /// ccd: where the axial points stand ("face", "rotatable": circumscribed, "inscribed")
  /// and alpha (0: the kind's, 1 face-centred, (2^k)^(1/4) otherwise).
  std::string composite = "face";
  double alpha = 0.0;
  /// Response surfaces: the fitted optimum sought, the smallest response (or the largest).
  bool maximise = false;
  /// Response-surface designs run at coded levels in [-1, 1] between each factor's two levels
  /// (a rotatable ccd beyond them) and fit the full second-order model.
  bool surface() const {
    return type == DesignType::kCentralComposite || type == DesignType::kBoxBehnken || type == DesignType::kThreeLevel ||
           type == DesignType::kGrid;
  }
  /// Sampling designs draw factor values from distributions (no levels, no effects).
  bool sampling() const {
    return type == DesignType::kSobol || type == DesignType::kMorris || type == DesignType::kLatinHypercube;
  }
};

/// A parameter set to one value on every run (a plan's [fixed] table).
struct FixedParameter {
  std::string parameter;
  std::optional<double> value;  ///< or
  std::string label;
};

struct Plan {
  std::string name;
  std::string source;  ///< the file it was read from, for messages ("" when built in C++)
  std::string robot;   ///< "cdpr3", "cdpr4" or a robot file (relative to the plan file's folder); "" when none is needed
  core::EvaluationOptions options;
  double rw_spacing = 0.05;  ///< grid of every RW_max search, m
  core::BoxShape rw_shape = core::BoxShape::kFree;
  RwSearch rw_search = RwSearch::kColumns;  ///< how every RW_max finds its feasible nodes
  std::vector<FixedParameter> fixed;  ///< applied to the robot before the factors
  PlanDesign design;
  std::vector<PlanFactor> factors;
  std::vector<PlanResponse> responses;
  /// Checked after the runs (studies/plan/expectation_check.hpp); none: nothing is asserted.
  std::vector<PlanExpectation> expectations;
  /// True when a response needs RW_C (every run's RW_max first).
  bool needs_rw_c() const;
  /// True when a response needs every run's RW_max (RW_C or its volume).
  bool needs_rw_max() const;
  /// Every response's values' names, in order (errors_at: name[1], name[2], ...).
  std::vector<std::string> value_names() const;
  /// True when some factor is a parameter or some response measures a robot.
  bool needs_robot() const;
};

}  // namespace cdpr::studies
