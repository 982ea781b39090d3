#include "studies/calibration/design_study.hpp"

#include <fmt/format.h>
#include <fmt/os.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <numeric>

#include "core/equilibrium/equilibrium_model.hpp"
#include "sensitivity/sobol_points.hpp"
#include "core/robot/frame.hpp"
#include "studies/output/json_output.hpp"
#include "studies/workspace/workspace_study.hpp"

namespace cdpr::studies {

namespace {

bool feasible_at(const core::EquilibriumModel& model, const core::Vec3& p) {
  return core::inside_frame(model.robot(), p) && model.solve(core::Command{p}).feasible();
}

// The nodes of an n x n x n grid over the box (n^3 nearest the design's size).
std::vector<core::Vec3> grid_nodes(const core::AxisBox& box, int poses) {
  const int n = std::max(2, static_cast<int>(std::lround(std::cbrt(static_cast<double>(poses)))));
  std::vector<core::Vec3> nodes;
  for (int i = 0; i < n; ++i) {
    for (int j = 0; j < n; ++j) {
      for (int k = 0; k < n; ++k) {
        const core::Vec3 t(i, j, k);
        nodes.push_back(box.min + (box.max - box.min).cwiseProduct(t / (n - 1)));
      }
    }
  }
  return nodes;
}

}  // namespace

core::AxisBox rw_max_candidate_box(const core::Robot& robot, const core::EvaluationOptions& options, double* spacing) {
  const core::Frame frame(robot);
  *spacing = (frame.box_max() - frame.box_min()).maxCoeff() / 50.0;
  StudyContext ctx{robot, options};
  ctx.engine.progress = false;
  const Workspace ws = compute_workspace(ctx, {*spacing});
  if (!ws.rw_max) {
    throw std::invalid_argument(fmt::format("{}: no feasible box at {:.3g} m spacing for the design's candidates; pass --box",
                                            robot.name, *spacing));
  }
  // One spacing in from every face: measured poses off the nominal's by the model's error
  // stay inside the frame (RW_max reaches the hull of the pulleys and the floor).
  const core::Vec3 margin = core::Vec3::Constant(*spacing);
  const core::AxisBox inner{ws.rw_max->min + margin, ws.rw_max->max - margin};
  if ((inner.max - inner.min).minCoeff() > 0.0) return inner;
  *spacing = 0.0;  // RW_max is too thin to shrink: itself
  return *ws.rw_max;
}

std::vector<core::Vec3> sobol_poses(const core::AxisBox& box, std::size_t n) {
  const Eigen::MatrixXd u = sensitivity::sobol_points(n, 3);
  std::vector<core::Vec3> out;
  for (Eigen::Index r = 0; r < u.rows(); ++r) out.push_back(box.min + (box.max - box.min).cwiseProduct(core::Vec3(u.row(r).transpose())));
  return out;
}

std::vector<core::Vec3> feasible_poses(const core::Robot& robot, const core::EvaluationOptions& options,
                                       const std::vector<core::Vec3>& poses) {
  const core::EquilibriumModel model(robot, options);
  std::vector<core::Vec3> out;
  for (const core::Vec3& p : poses) {
    if (feasible_at(model, p)) out.push_back(p);
  }
  return out;
}

CampaignDesign design_campaign(const CalibrationParameters& parameters, const core::EvaluationOptions& options,
                               const DesignRequest& request) {
  if (!(request.noise.position > 0.0) || !std::isfinite(request.noise.position)) {
    throw std::invalid_argument(fmt::format("--noise = {} m must be finite and > 0", request.noise.position));
  }
  const bool oriented = parameters.robot_at(parameters.nominal_values()).rigid_platform() && request.noise.orientation;
  if (oriented && (!(request.noise.rotation > 0.0) || !std::isfinite(request.noise.rotation))) {
    throw std::invalid_argument(fmt::format("--noise-rotation = {} rad must be finite and > 0", request.noise.rotation));
  }
  const core::Robot nominal = parameters.robot_at(parameters.nominal_values());
  CampaignDesign d;
  d.offered = request.candidates.size();
  const std::vector<core::Vec3> usable = feasible_poses(nominal, options, request.candidates);
  d.scale = unit_information_scale(parameters, options, usable, request.noise);
  const std::vector<CandidatePose> candidates = candidate_poses(parameters, options, usable, request.noise, d.scale);
  d.feasible = candidates.size();
  d.exchange = exchange_design(candidates, request.poses, request.criterion, request.seed);
  std::vector<const CandidatePose*> chosen;
  for (std::size_t c : d.exchange.chosen) {
    chosen.push_back(&candidates[c]);
    d.poses.push_back(candidates[c].p_des);
  }
  d.predicted_covariance = predicted_covariance(chosen, d.scale);
  for (Eigen::Index j = 0; j < d.predicted_covariance.rows(); ++j) d.predicted_sigma.push_back(std::sqrt(std::max(0.0, d.predicted_covariance(j, j))));
  d.random = random_design_criteria(candidates, request.poses, request.criterion, request.random_designs, request.seed);
  d.random_mean = std::accumulate(d.random.begin(), d.random.end(), 0.0) / static_cast<double>(d.random.size());
  d.random_best = larger_is_better(request.criterion) ? *std::max_element(d.random.begin(), d.random.end())
                                                      : *std::min_element(d.random.begin(), d.random.end());
  const std::vector<CandidatePose> grid =
      candidate_poses(parameters, options, feasible_poses(nominal, options, grid_nodes(request.box, request.poses)), request.noise, d.scale);
  d.grid_poses = grid.size();
  std::vector<const CandidatePose*> grid_design;
  for (const CandidatePose& c : grid) grid_design.push_back(&c);
  d.grid = grid_design.empty() ? std::nan("") : design_criterion(grid_design, request.criterion);
  return d;
}

nlohmann::json design_json(const CampaignDesign& d, const CalibrationParameters& parameters, const DesignRequest& request) {
  nlohmann::json sigmas = nlohmann::json::array();
  for (std::size_t j = 0; j < d.predicted_sigma.size(); ++j) {
    const CalibrationParameter& p = parameters.parameters()[j];
    sigmas.push_back({{"name", p.name}, {"unit", p.unit}, {"nominal", p.nominal}, {"predicted_sigma", d.predicted_sigma[j]},
                      {"criterion_scale", d.scale[j]}});
  }
  nlohmann::json poses = nlohmann::json::array();
  for (const core::Vec3& p : d.poses) poses.push_back(vec3_json(p));
  return {{"criterion", to_string(request.criterion)}, {"larger_is_better", larger_is_better(request.criterion)},
          {"poses", request.poses}, {"noise", request.noise.position},
          {"orientation_measured", parameters.robot_at(parameters.nominal_values()).rigid_platform() && request.noise.orientation},
          {"noise_rotation", request.noise.rotation}, {"seed", request.seed},
          {"candidates", {{"offered", d.offered}, {"feasible", d.feasible}}},
          {"designed", {{"criterion", d.exchange.criterion}, {"sweeps", d.exchange.sweeps}, {"exchanges", d.exchange.exchanges}}},
          {"random", {{"designs", d.random.size()}, {"mean", d.random_mean}, {"best", d.random_best}, {"criteria", d.random}}},
          {"grid", {{"poses", d.grid_poses}, {"criterion", number_or_null(d.grid)}, {"box", box_json(request.box)}}},
          {"box_source", request.box_source},
          {"parameters", sigmas}, {"designed_poses", poses}};
}

void write_design(const std::string& dir, const CampaignDesign& design, const CalibrationParameters& parameters,
                  const DesignRequest& request) {
  std::filesystem::create_directories(dir);
  {
    auto out = fmt::output_file(dir + "/poses.csv");
    out.print("x_des,y_des,z_des\n");
    for (const core::Vec3& p : design.poses) out.print("{:.17g},{:.17g},{:.17g}\n", p.x(), p.y(), p.z());
  }
  write_json(dir + "/design.json", with_build(design_json(design, parameters, request)));
}

}  // namespace cdpr::studies
