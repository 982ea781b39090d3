#pragma once
// `cdpr calibrate design` (docs/calibration.md): candidates in the feasible workspace, the
// exchange design, and what it is worth beside random designs of the same size and a
// regular grid; poses.csv and design.json.

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "core/workspace/workspace.hpp"
#include "studies/calibration/campaign_design.hpp"

namespace cdpr::studies {

struct DesignRequest {
  int poses = 30;
  DesignCriterion criterion = DesignCriterion::kD;
  MeasurementNoise noise;  ///< the tracker's
  std::uint64_t seed = 1;
  std::vector<core::Vec3> candidates;  ///< desired poses offered
  core::AxisBox box;                   ///< where the regular grid is laid
  std::string box_source = "--box";    ///< how the box was chosen, for design.json
  int random_designs = 20;
};

struct CampaignDesign {
  ExchangeResult exchange;
  std::vector<core::Vec3> poses;  ///< the designed desired poses
  std::vector<double> random;     ///< the random designs' criteria
  double random_mean = 0.0, random_best = 0.0;
  std::size_t grid_poses = 0;  ///< feasible nodes of the regular grid
  double grid = 0.0;           ///< its criterion
  std::vector<double> predicted_sigma;  ///< per parameter, its unit
  Eigen::MatrixXd predicted_covariance;  ///< the parameters', their units
  std::size_t offered = 0, feasible = 0;  ///< candidates
  std::vector<double> scale;  ///< the parameters' scale in the criteria
};

/// Where candidates go by default: RW_max of the nominal model (the largest feasible box, the
/// column search or every node as `cdpr study workspace` finds it) on a grid of 1/50 of the
/// frame's largest extent, less one spacing on every side (RW_max reaches the frame's hull and
/// floor, where a measured pose would fall outside); `spacing` returns that spacing, or 0 when
/// RW_max is too thin to shrink and is returned itself.
/// @throws std::invalid_argument when the model has no feasible box.
core::AxisBox rw_max_candidate_box(const core::Robot& robot, const core::EvaluationOptions& options, double* spacing);

/// The first n Sobol' points in the box.
std::vector<core::Vec3> sobol_poses(const core::AxisBox& box, std::size_t n);

/// The poses where the nominal model is feasible with the standard command (the best-three
/// model's chosen set, or every cable's equilibrium).
std::vector<core::Vec3> feasible_poses(const core::Robot& robot, const core::EvaluationOptions& options,
                                       const std::vector<core::Vec3>& poses);

/// The design. @throws std::invalid_argument as exchange_design does.
CampaignDesign design_campaign(const CalibrationParameters& parameters, const core::EvaluationOptions& options,
                               const DesignRequest& request);

nlohmann::json design_json(const CampaignDesign& design, const CalibrationParameters& parameters, const DesignRequest& request);

/// DIR/poses.csv (x_des,y_des,z_des: `cdpr calibrate simulate` and a tracker's plan read it)
/// and DIR/design.json.
void write_design(const std::string& dir, const CampaignDesign& design, const CalibrationParameters& parameters,
                  const DesignRequest& request);

}  // namespace cdpr::studies
