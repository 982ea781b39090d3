#include "studies/calibration/campaign_design.hpp"

#include <fmt/format.h>

#include <Eigen/Cholesky>
#include <Eigen/Eigenvalues>
#include <Eigen/LU>
#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>
#include <stdexcept>

#include "core/robot/random_points.hpp"
#include "studies/calibration/pose_prediction.hpp"
#include "studies/compensation/command_execution.hpp"

namespace cdpr::studies {

DesignCriterion parse_design_criterion(const std::string& text) {
  if (text == "D" || text == "d") return DesignCriterion::kD;
  if (text == "A" || text == "a") return DesignCriterion::kA;
  if (text == "E" || text == "e") return DesignCriterion::kE;
  throw std::invalid_argument(fmt::format("--criterion \"{}\": expected D, A or E", text));
}

std::string to_string(DesignCriterion criterion) {
  switch (criterion) {
    case DesignCriterion::kD:
      return "D";
    case DesignCriterion::kA:
      return "A";
    case DesignCriterion::kE:
      return "E";
  }
  return "D";
}

bool larger_is_better(DesignCriterion criterion) { return criterion != DesignCriterion::kA; }

namespace {

// A tiny ridge keeps M - A_i invertible while a design has fewer rows than parameters.
constexpr double kRidge = 1e-10;
constexpr std::size_t kEigenShortlist = 32;  // E: candidates screened by the A score, then exact

Eigen::MatrixXd information(const std::vector<const CandidatePose*>& design, Eigen::Index n) {
  Eigen::MatrixXd M = Eigen::MatrixXd::Zero(n, n);
  for (const CandidatePose* c : design) M.noalias() += c->J.transpose() * c->J;
  return M;
}

double criterion_of(const Eigen::MatrixXd& M, DesignCriterion criterion) {
  const Eigen::Index n = M.rows();
  const Eigen::MatrixXd ridged = M + kRidge * Eigen::MatrixXd::Identity(n, n);
  switch (criterion) {
    case DesignCriterion::kD: {
      const Eigen::LDLT<Eigen::MatrixXd> ldlt(ridged);
      return ldlt.vectorD().array().log().sum();
    }
    case DesignCriterion::kA:
      return ridged.inverse().trace();
    case DesignCriterion::kE:
      return Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd>(M, Eigen::EigenvaluesOnly).eigenvalues()[0];
  }
  return 0.0;
}

// How much adding candidate c to the information whose inverse is B helps (larger: better):
// log det(I + J B J^T) for D, the trace removed by Woodbury, tr(S^-1 W^T W), for A and E.
double gain(const Eigen::MatrixXd& B, const CandidatePose& c, DesignCriterion criterion) {
  const Eigen::MatrixXd W = B * c.J.transpose();
  // 3 x 3, or 6 x 6 with a rigid platform's orientation rows.
  const Eigen::MatrixXd S = Eigen::MatrixXd::Identity(c.J.rows(), c.J.rows()) + c.J * W;
  if (criterion == DesignCriterion::kD) return std::log(S.determinant());
  return (S.inverse() * (W.transpose() * W)).trace();
}

bool better(double a, double b, DesignCriterion criterion) {
  const double margin = 1e-10 * std::max(1.0, std::abs(b));
  return larger_is_better(criterion) ? a > b + margin : a < b - margin;
}

// The best replacement for design position d (or d's own candidate when none improves).
std::size_t best_replacement(const std::vector<CandidatePose>& candidates, const std::vector<std::size_t>& chosen,
                             std::size_t d, const Eigen::MatrixXd& M, DesignCriterion criterion, double* value) {
  const Eigen::Index n = M.rows();
  const Eigen::MatrixXd reduced = M - candidates[chosen[d]].J.transpose() * candidates[chosen[d]].J;
  const Eigen::MatrixXd B = (reduced + kRidge * Eigen::MatrixXd::Identity(n, n)).inverse();
  std::vector<char> in_design(candidates.size(), 0);
  for (std::size_t c : chosen) in_design[c] = 1;
  std::vector<std::pair<double, std::size_t>> scores;
  for (std::size_t j = 0; j < candidates.size(); ++j) {
    if (!in_design[j] || j == chosen[d]) scores.emplace_back(gain(B, candidates[j], criterion), j);
  }
  std::size_t keep = criterion == DesignCriterion::kE ? std::min(kEigenShortlist, scores.size()) : 1;
  std::partial_sort(scores.begin(), scores.begin() + static_cast<std::ptrdiff_t>(keep), scores.end(),
                    [](const auto& a, const auto& b) { return a.first > b.first || (a.first == b.first && a.second < b.second); });
  std::size_t best = chosen[d];
  *value = criterion_of(M, criterion);
  for (std::size_t k = 0; k < keep; ++k) {
    const CandidatePose& c = candidates[scores[k].second];
    const double v = criterion_of(reduced + c.J.transpose() * c.J, criterion);
    if (better(v, *value, criterion)) {
      *value = v;
      best = scores[k].second;
    }
  }
  return best;
}

// `poses` distinct candidate indices, a seeded partial Fisher-Yates shuffle.
std::vector<std::size_t> random_subset(std::size_t candidates, int poses, std::uint64_t seed, std::uint64_t stream) {
  std::vector<std::size_t> order(candidates);
  std::iota(order.begin(), order.end(), std::size_t{0});
  for (std::size_t i = 0; i < static_cast<std::size_t>(poses); ++i) {
    const double u = core::keyed_uniform(seed, stream, i);
    const std::size_t j = i + std::min(candidates - i - 1, static_cast<std::size_t>(u * static_cast<double>(candidates - i)));
    std::swap(order[i], order[j]);
  }
  order.resize(static_cast<std::size_t>(poses));
  return order;
}

std::vector<const CandidatePose*> pointers(const std::vector<CandidatePose>& candidates, const std::vector<std::size_t>& chosen) {
  std::vector<const CandidatePose*> out;
  for (std::size_t c : chosen) out.push_back(&candidates[c]);
  return out;
}

}  // namespace

std::vector<CandidatePose> candidate_poses(const CalibrationParameters& parameters, const core::EvaluationOptions& options,
                                           const std::vector<core::Vec3>& poses, const MeasurementNoise& noise,
                                           const std::vector<double>& scale) {
  const bool orientation = parameters.robot_at(parameters.nominal_values()).rigid_platform() && noise.orientation;
  const core::Robot nominal = parameters.robot_at(parameters.nominal_values());
  std::vector<CandidatePose> out;
  for (const core::Vec3& p : poses) {
    Measurement m;
    m.p_des = m.measured = p;
    m.commanded = standard_lengths(nominal, p, options);
    m.sigma = noise.position;
    core::SetStatus status = core::SetStatus::kNotConverged;
    const std::optional<PosePrediction> prediction = predict_pose(nominal, m, options, &status);
    Eigen::MatrixXd dx;
    if (!prediction || !prediction_derivatives(parameters, parameters.nominal_values(), options, *prediction, &dx)) continue;
    // At the nominal the measured orientation is the predicted one: the rotation's rows are dw.
    Eigen::MatrixXd J(orientation ? 6 : 3, dx.cols());
    J.topRows(3) = dx.topRows(3) / noise.position;
    if (orientation) J.bottomRows(3) = dx.bottomRows(3) / noise.rotation;
    for (Eigen::Index j = 0; j < J.cols(); ++j) J.col(j) *= scale[static_cast<std::size_t>(j)];
    out.push_back({p, J});
  }
  return out;
}

std::vector<double> unit_information_scale(const CalibrationParameters& parameters, const core::EvaluationOptions& options,
                                           const std::vector<core::Vec3>& poses, const MeasurementNoise& noise) {
  const std::vector<double> ones(static_cast<std::size_t>(parameters.size()), 1.0);
  const std::vector<CandidatePose> raw = candidate_poses(parameters, options, poses, noise, ones);
  std::vector<double> scale(ones.size(), 1.0);
  for (std::size_t j = 0; j < scale.size(); ++j) {
    double sum = 0.0;
    for (const CandidatePose& c : raw) sum += c.J.col(static_cast<Eigen::Index>(j)).squaredNorm();
    if (sum > 0.0) scale[j] = 1.0 / std::sqrt(sum / static_cast<double>(raw.size()));
  }
  return scale;
}

double design_criterion(const std::vector<const CandidatePose*>& design, DesignCriterion criterion) {
  return criterion_of(information(design, design.front()->J.cols()), criterion);
}

ExchangeResult exchange_design(const std::vector<CandidatePose>& candidates, int poses, DesignCriterion criterion,
                               std::uint64_t seed) {
  if (candidates.size() < static_cast<std::size_t>(poses) || poses < 1) {
    throw std::invalid_argument(fmt::format("--poses {}: needs at least as many feasible candidates ({} here)", poses, candidates.size()));
  }
  const Eigen::Index n = candidates.front().J.cols();
  const Eigen::Index coordinates = poses * candidates.front().J.rows();
  if (coordinates < n) throw std::invalid_argument(fmt::format("--poses {} gives {} coordinates for {} parameters", poses, coordinates, n));
  ExchangeResult r{random_subset(candidates.size(), poses, seed, 0), 0.0, 0, 0};
  Eigen::MatrixXd M = information(pointers(candidates, r.chosen), n);
  constexpr int kMaxSweeps = 100;
  for (bool improved = true; improved && r.sweeps < kMaxSweeps; ++r.sweeps) {
    improved = false;
    for (std::size_t d = 0; d < r.chosen.size(); ++d) {
      double value = 0.0;
      const std::size_t best = best_replacement(candidates, r.chosen, d, M, criterion, &value);
      if (best == r.chosen[d]) continue;
      M += candidates[best].J.transpose() * candidates[best].J - candidates[r.chosen[d]].J.transpose() * candidates[r.chosen[d]].J;
      r.chosen[d] = best;
      ++r.exchanges;
      improved = true;
    }
  }
  r.criterion = criterion_of(information(pointers(candidates, r.chosen), n), criterion);
  return r;
}

std::vector<double> random_design_criteria(const std::vector<CandidatePose>& candidates, int poses, DesignCriterion criterion,
                                           int count, std::uint64_t seed) {
  std::vector<double> out;
  for (int k = 0; k < count; ++k) {
    const std::vector<std::size_t> chosen = random_subset(candidates.size(), poses, seed, 1 + static_cast<std::uint64_t>(k));
    out.push_back(design_criterion(pointers(candidates, chosen), criterion));
  }
  return out;
}

Eigen::MatrixXd predicted_covariance(const std::vector<const CandidatePose*>& design, const std::vector<double>& scale) {
  const Eigen::MatrixXd M = information(design, design.front()->J.cols());
  const Eigen::VectorXd S = Eigen::Map<const Eigen::VectorXd>(scale.data(), static_cast<Eigen::Index>(scale.size()));
  return S.asDiagonal() * M.completeOrthogonalDecomposition().pseudoInverse() * S.asDiagonal();
}

}  // namespace cdpr::studies
