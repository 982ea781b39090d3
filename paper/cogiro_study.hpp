#pragma once
// `cdpr study cogiro`: the paper's questions (§3-4.3) asked of CoGiRo, a rigid platform on
// eight cables, with SR, DR and no pulleys: the z = 2 m plane maps and R_V curves of the
// position and orientation errors, the paper's 2^3 plan (Table 2's levels) on the position
// and orientation indices over its RW_C, and the (r_p, h) maps with their lines of minima.
//
// It lives in paper/ rather than studies/: it runs the paper's plan and map (paper_plan,
// optimum_study) at the paper's levels and sets its answers beside the paper's (DR beats SR,
// the J:r_p interaction dominates, h = k r_p per joint); studies/ knows nothing of the paper.

#include <limits>
#include <optional>
#include <string>
#include <vector>

#include "paper/optimum_study.hpp"
#include "studies/experiment/robot_experiment.hpp"
#include "studies/plane/plane_study.hpp"
#include "studies/volume/volume_study.hpp"

namespace cdpr::paper {

struct CogiroSettings {
  studies::ExperimentSettings plan;  ///< every global index and RW_max search
  studies::PlaneSettings plane{2.0, 81};
  studies::VolumeSettings volume;    ///< the limits of the R_V and the cells
  int n_rp = 16, n_h = 16;           ///< the (r_p, h) maps
  bool search = true;                ///< the golden-section search for the optimum in the field
  bool quick = false;                ///< a reduced resolution: replaces the resolutions above
  CogiroSettings();
};

/// The settings a run uses: `settings`, or with --quick its reduced resolution.
CogiroSettings resolved(const CogiroSettings& settings);

/// The optimum map's settings of a run (the plan's index and RW_max, the map's resolution).
OptimumSettings optimum_settings(const CogiroSettings& settings);

/// `base` (CoGiRo with the command line's cable, mass, platform, ...) with `pulley` on every
/// cable. @throws std::invalid_argument for an invalid pulley or a base that is no rigid platform.
core::Robot cogiro_with(const core::Robot& base, const core::PulleyDesign& pulley);

/// The three pulley designs compared: SR and DR with the base's pulley dimensions (the
/// paper's §3 pulley, h = 100 mm, r_p = 66.5 mm) and none (h = r_p = 0).
std::vector<core::PulleyDesign> cogiro_pulleys(const core::Robot& base);

struct CogiroConfiguration {
  core::Robot robot;
  std::string name;  ///< "cogiro_sr"
  studies::PlaneSummary plane;
  studies::VolumeSummary volume;
  studies::GlobalIndex index;  ///< over the plan's RW_C
};

struct CogiroResult {
  explicit CogiroResult(studies::RobotExperiment plan) : experiment(std::move(plan)) {}
  std::vector<CogiroConfiguration> configurations;  ///< SR, DR, none
  studies::RobotExperiment experiment;              ///< the paper's plan on CoGiRo
  studies::ExperimentResult plan;                   ///< runs, RW_C, position and orientation effects
  OptimumResult optimum;                            ///< SR and DR maps over the plan's RW_C
  const CogiroConfiguration& of(core::Joint joint) const;
};

/// A line of minima h = k r_p of one map, beside the paper's line for CDPR4.
struct CogiroLine {
  core::Joint joint = core::Joint::kSR;
  std::optional<sensitivity::OriginLineFit> per_r_p, per_h;  ///< none: fewer than 2 interior minima
  std::size_t interior_per_r_p = 0, interior_per_h = 0;      ///< minima inside the map
  double paper_slope = 0.0;                                  ///< eq. (17) or (18)
};

/// The paper's three conclusions asked of CoGiRo, with the numbers that answer them.
struct CogiroAnswers {
  struct Joints {
    double sr = 0.0, dr = 0.0;  ///< m or rad
    bool dr_lower() const { return dr < sr; }
  };
  /// 1. Does DR still beat SR: the §3 pulleys over RW_C, the plan's mean over each joint's
  /// four tests (their difference is the effect J), the best index of each map's field.
  Joints position, orientation, plan_position, plan_orientation, optimum;
  /// The smallest orientation index on the orientation map's nodes in the field (NaN: none).
  Joints optimum_orientation{std::numeric_limits<double>::quiet_NaN(), std::numeric_limits<double>::quiet_NaN()};
  /// 2. Does J:r_p still dominate: the effects by decreasing magnitude (orientation: empty
  /// without orientation effects).
  std::vector<doe::EffectEstimate> position_ranking, orientation_ranking;
  /// 3. Is there a line h = k r_p per joint: the fitted lines of the position and orientation maps.
  std::vector<CogiroLine> position_lines, orientation_lines;

  static constexpr const char* kPaperDominant = "J:r_p";  ///< the paper's largest effect (§4.2.2)
  bool joint_rp_dominates(const std::vector<doe::EffectEstimate>& ranking) const {
    return !ranking.empty() && ranking.front().label == kPaperDominant;
  }
};

/// The answers of a result.
CogiroAnswers cogiro_answers(const CogiroResult& result);

/// @throws std::invalid_argument for a bad setting, before any work.
void validate(const studies::StudyContext& ctx, const CogiroSettings& settings);

/// Runs every part (the planes and volumes written into ctx.out_dir/<joint>/{plane,volume});
/// each is a stage, so that a resumed run skips the finished ones.
CogiroResult run_cogiro(const studies::StudyContext& ctx, const CogiroSettings& settings);

}  // namespace cdpr::paper
