#pragma once
// Which poses to measure (docs/calibration.md): K poses among candidates that maximise the
// Fisher information M = sum_i J_i^T J_i / sigma^2 of the identified parameters, by a
// Fedorov exchange (each design pose swapped for the candidate that improves the criterion
// most, sweep after sweep, until none does), as R's AlgDesign does.

#include <Eigen/Core>
#include <cstdint>
#include <string>
#include <vector>

#include "studies/calibration/calibration_parameters.hpp"
#include "studies/calibration/measurement_file.hpp"

namespace cdpr::studies {

enum class DesignCriterion {
  kD,  ///< maximise log det M
  kA,  ///< minimise trace M^-1 (the sum of the parameters' variances)
  kE,  ///< maximise the smallest eigenvalue of M
};

/// "D", "A" or "E". @throws std::invalid_argument otherwise.
DesignCriterion parse_design_criterion(const std::string& text);
std::string to_string(DesignCriterion criterion);

/// A candidate pose and the whitened derivatives of its predicted pose (3 x P, or 6 x P with
/// the orientation, per unit of the design's parameter scale).
struct CandidatePose {
  core::Vec3 p_des = core::Vec3::Zero();
  Eigen::MatrixXd J;
};

/// The candidates at `poses` on the nominal robot (the standard command at each): the poses
/// where the model is feasible and its derivatives exist; `scale` (one per parameter) is
/// applied to the columns. Others are left out. A rigid platform's orientation rows are
/// there when the tracker measures it.
std::vector<CandidatePose> candidate_poses(const CalibrationParameters& parameters, const core::EvaluationOptions& options,
                                           const std::vector<core::Vec3>& poses, const MeasurementNoise& noise,
                                           const std::vector<double>& scale);

/// Per-parameter scale that makes the candidates' root-mean-square column norm 1: the A and E
/// criteria then weigh every parameter alike whatever its unit.
std::vector<double> unit_information_scale(const CalibrationParameters& parameters, const core::EvaluationOptions& options,
                                           const std::vector<core::Vec3>& poses, const MeasurementNoise& noise);

/// The criterion of a design (the value reported: log det M, trace M^-1 or lambda_min M, in
/// the scaled parameters), and whether a larger value is better.
double design_criterion(const std::vector<const CandidatePose*>& design, DesignCriterion criterion);
bool larger_is_better(DesignCriterion criterion);

struct ExchangeResult {
  std::vector<std::size_t> chosen;  ///< indices into the candidates, in design order
  double criterion = 0.0;
  int sweeps = 0;
  int exchanges = 0;
};

/// The Fedorov exchange from a random design of `poses` candidates (seeded).
/// @throws std::invalid_argument when there are fewer candidates than poses, or K poses give
///         fewer coordinates than parameters.
ExchangeResult exchange_design(const std::vector<CandidatePose>& candidates, int poses, DesignCriterion criterion,
                               std::uint64_t seed);

/// `count` random designs of `poses` distinct candidates (seeded): their criteria.
std::vector<double> random_design_criteria(const std::vector<CandidatePose>& candidates, int poses, DesignCriterion criterion,
                                           int count, std::uint64_t seed);

/// The parameters' predicted covariance with the design (the pseudo-inverse of M, back in
/// their units).
Eigen::MatrixXd predicted_covariance(const std::vector<const CandidatePose*>& design, const std::vector<double>& scale);

}  // namespace cdpr::studies
