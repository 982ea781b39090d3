#pragma once
// Running a plan: the design's runs (replicates and centre points included), each run's
// robot with its factors' levels, RW_C when a response needs it, every response, and the
// analysis of each: effects and Lenth's margins for two-level designs, the ANOVA of main
// effects and two-factor interactions for mixed-level or replicated ones.

#include <optional>
#include <string>
#include <vector>

#include "doe/effects.hpp"
#include "doe/factorial_anova.hpp"
#include "doe/fractional_plan.hpp"
#include "doe/lenth.hpp"
#include "doe/response_surface_design.hpp"
#include "doe/second_order_model.hpp"
#include "sensitivity/morris.hpp"
#include "sensitivity/sample_statistics.hpp"
#include "sensitivity/sobol_indices.hpp"
#include "studies/plan/plan.hpp"
#include "studies/study_context.hpp"

namespace cdpr::studies {

/// The runs of a design in standard order and how to analyse them.
struct DesignTable {
  std::vector<doe::Factor> factors;
  std::optional<doe::FractionalPlan> two_level;  ///< full two-level or fractional: Yates and aliases
  doe::FactorialPlan rows;                       ///< the distinct runs (standard order)
  bool screening = false;                        ///< Plackett-Burman: main effects only
  std::optional<doe::SurfaceDesign> surface;     ///< response-surface designs: the coded runs
};

/// @throws std::invalid_argument for a design its factors cannot have (a fraction of
///         non-two-level factors, centre points of a categorical factor, ...).
DesignTable design_table(const Plan& plan);

/// What is measured on a distinct run (the stage-cache value of a run).
struct PlanRunValues {
  std::vector<double> values;
  std::vector<double> errors;  ///< estimated error of each value (global indices), else NaN
  std::size_t index_solves = 0;
  std::optional<core::AxisBox> rw_max;
};

/// The values of a batch of sampled runs: a stage.
struct PlanBatchValues {
  std::vector<PlanRunValues> runs;
};

struct PlanRun {
  std::size_t standard_order = 0;  ///< 0-based, over every run (replicates, then centre points)
  std::size_t run_order = 0;       ///< position in the randomised run order
  std::size_t row = 0;             ///< the distinct run it repeats (centre points: past the rows)
  int replicate = 0;
  bool centre = false;
  std::vector<std::string> levels;  ///< of each factor, as written
  core::Robot robot;
  core::EvaluationOptions options;
  std::optional<core::AxisBox> rw_max;
  std::vector<double> values;  ///< every response value (Plan value names), NaN if none
  std::vector<double> errors;  ///< their estimated errors (global indices), else NaN
  std::size_t index_solves = 0;  ///< desired poses its global indices evaluated
};

/// The second-order model of a response-surface design's response, in coded units (-1 and
/// +1 at each factor's two levels).
struct SurfaceAnalysis {
  doe::SecondOrderFit fit;
  doe::CanonicalAnalysis canonical;
  doe::BoxOptimum optimum;                ///< the design's goal inside the factor box [-1, 1]^k
  std::optional<doe::LineOfOptima> line;  ///< two factors: the best second factor for each first
};

/// The analysis of one response value.
struct ValueAnalysis {
  std::string name;
  std::optional<doe::EffectTable> effects;    ///< two-level designs
  std::optional<doe::LenthResult> lenth;
  std::optional<doe::FactorialAnova> anova;   ///< mixed-level or replicated designs
  std::optional<double> curvature;            ///< mean at the centre points - mean of the others
  std::optional<sensitivity::SobolResult> sobol;                 ///< sobol designs
  std::optional<std::vector<sensitivity::MorrisIndex>> morris;   ///< morris designs
  std::optional<sensitivity::SampleStatistics> statistics;       ///< sampling designs
  std::optional<SurfaceAnalysis> surface;                        ///< response-surface designs
  std::string not_analysed;                   ///< why, when a run has no value
};

struct PlanResult {
  Plan plan;
  std::optional<DesignTable> design;  ///< factorial designs (sampling designs: sampling_run.hpp)
  std::vector<PlanRun> runs;  ///< standard order
  std::optional<core::AxisBox> rw_c;
  std::vector<std::string> value_names;
  std::vector<ValueAnalysis> analyses;
  std::vector<ExpectationOutcome> expectations;  ///< of plan.expectations, in order
};

/// Checks the whole plan against its robot before any run: parameters and their levels
/// (each level applied to the robot and validated), the design, the responses.
/// @throws std::invalid_argument naming the factor or response, the value and the limit.
void validate_plan(const StudyContext& ctx, const Plan& plan);

/// The robot of the plan (preset or file) with its [fixed] parameters, validated.
/// @throws std::invalid_argument naming the parameter, the value and the limit.
core::Robot plan_robot(const Plan& plan);
/// The plan's model options with its [fixed] model switches.
core::EvaluationOptions plan_options(const Plan& plan);

/// The runs of a factorial or response-surface plan in standard order (levels, run order,
/// each run's robot), their value names, and no values. @pre not a sampling design.
PlanResult plan_runs(const Plan& plan);

/// Runs the plan (validated first); every run is a stage of ctx's cache (sampling designs:
/// every batch of runs).
PlanResult run_plan(const StudyContext& ctx, const Plan& plan);

/// The robot and options of a run: `base` with each factor's level (run->levels) applied, in
/// factor order; free factors are skipped. @throws std::invalid_argument naming the factor.
void configure_run(const Plan& plan, const core::Robot& base, PlanRun* run);
/// A numeric factor's natural value at a coded level (-1 and +1 its two levels).
double natural_level(const PlanFactor& factor, double coded);

/// Whether a level written as text is `level`: the same text, or both numbers within
/// `relative` of the larger's magnitude.
bool same_level(const std::string& written, const std::string& level, double relative);

/// The run's value of every factor (NaN for a categorical one), for the expressions.
std::vector<double> factor_values(const Plan& plan, const PlanRun& run);

}  // namespace cdpr::studies
