#include "studies/calibration/calibration_posterior.hpp"

#include <fmt/format.h>

#include <Eigen/Eigenvalues>
#include <fstream>
#include <nlohmann/json.hpp>
#include <stdexcept>

#include "core/robot/random_points.hpp"
#include "core/robot/robot_file.hpp"
#include "sensitivity/distribution.hpp"
#include "studies/calibration/calibration_parameters.hpp"

namespace cdpr::studies {

namespace {

nlohmann::json read_json(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw std::invalid_argument(fmt::format("{}: cannot read (a `cdpr calibrate fit` output folder?)", path));
  try {
    return nlohmann::json::parse(in);
  } catch (const nlohmann::json::exception& e) {
    throw std::invalid_argument(fmt::format("{}: {}", path, e.what()));
  }
}

}  // namespace

CalibrationPosterior read_calibration(const std::string& dir) {
  CalibrationPosterior out;
  out.calibrated = core::load_robot_file(dir + "/calibrated_robot.json");
  const std::string summary_path = dir + "/summary.json";
  const nlohmann::json summary = read_json(summary_path);
  try {
    for (const nlohmann::json& p : summary.at("parameters")) {
      out.names.push_back(p.at("name").get<std::string>());
      out.estimate.push_back(p.at("estimate").get<double>());
    }
    const auto n = static_cast<Eigen::Index>(out.names.size());
    out.covariance.resize(n, n);
    if (summary.contains("model")) out.model = summary.at("model").dump();
    const nlohmann::json& c = summary.at("covariance");
    if (c.size() != out.names.size()) throw std::invalid_argument("covariance: not one row per parameter");
    for (Eigen::Index i = 0; i < n; ++i) {
      for (Eigen::Index j = 0; j < n; ++j) out.covariance(i, j) = c.at(static_cast<std::size_t>(i)).at(static_cast<std::size_t>(j)).get<double>();
    }
  } catch (const nlohmann::json::exception& e) {
    throw std::invalid_argument(fmt::format("{}: {}", summary_path, e.what()));
  } catch (const std::invalid_argument& e) {
    throw std::invalid_argument(fmt::format("{}: {}", summary_path, e.what()));
  }
  return out;
}

std::vector<core::Robot> posterior_robots(const CalibrationPosterior& posterior, const core::EvaluationOptions& options,
                                          int count, std::uint64_t seed) {
  const CalibrationParameters parameters(posterior.names, posterior.calibrated, options);
  // The square root of the correlation, not of the covariance: units from m^2 to Pa^2 would
  // leave the small variances below the eigen solver's round-off.
  const Eigen::VectorXd sigma = posterior.covariance.diagonal().cwiseMax(0.0).cwiseSqrt();
  const Eigen::VectorXd inverse = sigma.unaryExpr([](double s) { return s > 0.0 ? 1.0 / s : 0.0; });
  const Eigen::MatrixXd correlation = inverse.asDiagonal() * posterior.covariance * inverse.asDiagonal();
  const Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> eigen(correlation);
  const Eigen::VectorXd spread = eigen.eigenvalues().cwiseMax(0.0).cwiseSqrt();
  const Eigen::MatrixXd root = sigma.asDiagonal() * eigen.eigenvectors() * spread.asDiagonal();
  const sensitivity::Distribution normal = sensitivity::Distribution::normal(0.0, 1.0);
  std::vector<core::Robot> robots;
  for (int s = 0; s < count; ++s) {
    Eigen::VectorXd z(root.cols());
    for (Eigen::Index k = 0; k < z.size(); ++k) {
      z[k] = normal.quantile(core::keyed_uniform(seed, static_cast<std::uint64_t>(s), static_cast<std::uint64_t>(k)));
    }
    const Eigen::VectorXd delta = root * z;
    std::vector<double> theta = posterior.estimate;
    for (std::size_t j = 0; j < theta.size(); ++j) theta[j] += delta[static_cast<Eigen::Index>(j)];
    try {
      robots.push_back(parameters.robot_at(theta));
    } catch (const std::invalid_argument& e) {
      throw std::invalid_argument(fmt::format("calibration draw {}: {}", s + 1, e.what()));
    }
  }
  return robots;
}

}  // namespace cdpr::studies
