#include "studies/calibration/calibration_fit.hpp"

#include <ceres/ceres.h>
#include <fmt/format.h>

#include <boost/math/distributions/chi_squared.hpp>
#include <cmath>
#include <memory>
#include <stdexcept>

#include "core/math/rotation.hpp"
#include "studies/calibration/measurement_cost.hpp"

namespace cdpr::studies {

RobustLoss parse_loss(const std::string& text) {
  if (text == "none") return {};
  const std::size_t colon = text.find(':');
  const std::string kind = text.substr(0, colon);
  if ((kind == "huber" || kind == "cauchy") && colon != std::string::npos) {
    char* end = nullptr;
    const std::string number = text.substr(colon + 1);
    const double delta = std::strtod(number.c_str(), &end);
    if (!number.empty() && *end == '\0' && delta > 0.0 && std::isfinite(delta)) {
      return {kind == "huber" ? RobustLoss::Kind::kHuber : RobustLoss::Kind::kCauchy, delta};
    }
  }
  throw std::invalid_argument(fmt::format("--loss \"{}\": expected none, huber:DELTA or cauchy:DELTA with DELTA > 0 (in "
                                          "standard deviations)", text));
}

std::string to_string(const RobustLoss& loss) {
  switch (loss.kind) {
    case RobustLoss::Kind::kNone:
      return "none";
    case RobustLoss::Kind::kHuber:
      return fmt::format("huber:{:g}", loss.delta);
    case RobustLoss::Kind::kCauchy:
      return fmt::format("cauchy:{:g}", loss.delta);
  }
  return "none";
}

namespace {

constexpr double kStartCauchy = 3.0;  // standard deviations

ceres::LossFunction* make_loss(const RobustLoss& loss) {
  switch (loss.kind) {
    case RobustLoss::Kind::kNone:
      return nullptr;
    case RobustLoss::Kind::kHuber:
      return new ceres::HuberLoss(loss.delta);
    case RobustLoss::Kind::kCauchy:
      return new ceres::CauchyLoss(loss.delta);
  }
  return nullptr;
}

std::size_t coordinates_of(const std::vector<Measurement>& rows) {
  std::size_t n = 0;
  for (const Measurement& m : rows) n += static_cast<std::size_t>(m.coordinates());
  return n;
}

void require_enough(const std::vector<Measurement>& rows, int parameters, const char* which) {
  const std::size_t coordinates = coordinates_of(rows);
  if (coordinates < static_cast<std::size_t>(parameters)) {
    throw std::invalid_argument(fmt::format("{} {} measurements give {} coordinates for {} parameters: at least {} coordinates "
                                            "are needed", which, rows.size(), coordinates, parameters, parameters));
  }
}

// Every measurement's prediction with the nominal robot; the rows it holds no equilibrium for.
struct Campaign {
  std::vector<PosePrediction> predictions;
  std::vector<Measurement> used;
  std::vector<std::pair<std::size_t, core::SetStatus>> excluded;
};

Campaign predict_campaign(const core::Robot& robot, const core::EvaluationOptions& options,
                          const std::vector<Measurement>& measurements) {
  Campaign c;
  for (const Measurement& m : measurements) {
    core::SetStatus status = core::SetStatus::kNotConverged;
    std::optional<PosePrediction> p = predict_pose(robot, m, options, &status);
    if (!p) {
      c.excluded.emplace_back(m.row, status);
      continue;
    }
    c.predictions.push_back(std::move(*p));
    c.used.push_back(m);
  }
  return c;
}

// The whitened residuals and Jacobian (per unit of z) of every block at z.
bool evaluate_blocks(const std::vector<const MeasurementCost*>& costs, const std::vector<double>& z, Eigen::VectorXd* r,
                     Eigen::MatrixXd* J) {
  const auto n = static_cast<Eigen::Index>(z.size());
  Eigen::Index rows = 0;
  for (const MeasurementCost* c : costs) rows += c->num_residuals();
  r->resize(rows);
  J->resize(rows, n);
  Eigen::Index at = 0;
  for (const MeasurementCost* cost : costs) {
    const Eigen::Index m = cost->num_residuals();
    Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor> block(m, n);
    const double* parameters[] = {z.data()};
    double* jacobians[] = {block.data()};
    if (!cost->Evaluate(parameters, r->data() + at, jacobians)) return false;
    J->middleRows(at, m) = block;
    at += m;
  }
  return true;
}

// The ceres::Problem of one round: a residual block per measurement on the scaled variables z.
class FitProblem {
 public:
  FitProblem(const Campaign& campaign, const FitContext* context, const FitOptions& fit, std::vector<double>* z) : z_(z) {
    for (std::size_t i = 0; i < campaign.used.size(); ++i) {
      auto* cost = new MeasurementCost(context, campaign.predictions[i], campaign.used[i]);
      costs_.push_back(cost);
      problem_.AddResidualBlock(cost, make_loss(fit.loss), z->data());
    }
  }

  ceres::Solver::Summary solve(int max_iterations) {
    ceres::Solver::Options options;
    options.linear_solver_type = ceres::DENSE_QR;
    options.max_num_iterations = max_iterations;
    options.function_tolerance = 1e-12;
    options.parameter_tolerance = 1e-12;
    options.gradient_tolerance = 1e-14;
    options.num_threads = 1;  // the blocks' warm starts follow one order: the same bits every run
    options.logging_type = ceres::SILENT;
    ceres::Solver::Summary summary;
    ceres::Solve(options, &problem_, &summary);
    return summary;
  }

  std::vector<PosePrediction> predictions() const {
    std::vector<PosePrediction> out;
    for (const MeasurementCost* c : costs_) out.push_back(c->prediction());
    return out;
  }

  bool evaluate(Eigen::VectorXd* r, Eigen::MatrixXd* J) const { return evaluate_blocks(costs_, *z_, r, J); }

  /// ceres::Covariance of z (dense SVD, the non-identifiable directions dropped).
  bool covariance(int null_space_rank, Eigen::MatrixXd* C) {
    ceres::Covariance::Options options;
    options.algorithm_type = ceres::DENSE_SVD;
    options.null_space_rank = null_space_rank;
    options.min_reciprocal_condition_number = 1e-18;
    options.num_threads = 1;
    ceres::Covariance covariance(options);
    const std::vector<std::pair<const double*, const double*>> blocks = {{z_->data(), z_->data()}};
    if (!covariance.Compute(blocks, &problem_)) return false;
    const auto n = static_cast<Eigen::Index>(z_->size());
    Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor> c(n, n);
    covariance.GetCovarianceBlock(z_->data(), z_->data(), c.data());
    *C = c;
    return true;
  }

 private:
  ceres::Problem problem_;
  std::vector<const MeasurementCost*> costs_;
  std::vector<double>* z_;
};

// Why the derivatives fail at the nominal: the first parameter whose derivative step makes the
// robot invalid (a radius stepped below 0, a lever arm below the radius), named with the reason.
std::string derivative_failure(const CalibrationParameters& parameters) {
  const std::vector<double> steps = parameters.derivative_steps();
  for (std::size_t j = 0; j < steps.size(); ++j) {
    for (const double sign : {-1.0, 1.0}) {
      std::vector<double> theta = parameters.nominal_values();
      theta[j] += sign * steps[j];
      try {
        parameters.robot_at(theta);
      } catch (const std::invalid_argument& e) {
        return fmt::format(": {} stepped by {:+g} {} for its derivative gives an invalid robot ({})",
                           parameters.parameters()[j].name, sign * steps[j], parameters.parameters()[j].unit, e.what());
      }
    }
  }
  return " (no equilibrium derivative at some measured pose)";
}

// Unit columns of the whitened Jacobian at the nominal: z_j = 1 moves the residuals by 1.
void scale_to_unit_columns(const Campaign& campaign, FitContext* context, const FitOptions& fit) {
  std::vector<double> z(context->nominal.size(), 0.0);
  FitProblem problem(campaign, context, fit, &z);
  Eigen::VectorXd r;
  Eigen::MatrixXd J;
  if (!problem.evaluate(&r, &J)) {
    throw std::runtime_error("the model's derivatives fail at the nominal parameters" + derivative_failure(*context->parameters));
  }
  for (std::size_t j = 0; j < z.size(); ++j) {
    const double norm = J.col(static_cast<Eigen::Index>(j)).norm();
    if (norm > 0.0) context->scale[j] /= norm;
  }
}


// Estimates, sigmas and correlations from the covariance of z.
void fill_parameters(const CalibrationParameters& parameters, const FitContext& context, const std::vector<double>& z,
                     const Eigen::MatrixXd& covariance_z, const std::vector<bool>& identifiable, CalibrationResult* out) {
  const auto n = static_cast<Eigen::Index>(z.size());
  const Eigen::VectorXd scale = Eigen::Map<const Eigen::VectorXd>(context.scale.data(), n);
  out->covariance = scale.asDiagonal() * covariance_z * scale.asDiagonal();
  out->correlation = Eigen::MatrixXd::Identity(n, n);
  const std::vector<double> theta = context.values(z.data());
  for (Eigen::Index j = 0; j < n; ++j) {
    const auto k = static_cast<std::size_t>(j);
    out->parameters.push_back({parameters.parameters()[k], theta[k], std::sqrt(std::max(0.0, out->covariance(j, j))), identifiable[k]});
    for (Eigen::Index l = 0; l < n; ++l) {
      const double d = std::sqrt(out->covariance(j, j) * out->covariance(l, l));
      if (l != j) out->correlation(j, l) = d > 0.0 ? out->covariance(j, l) / d : 0.0;
    }
  }
}

// Root mean square per component of the residuals' positions (or rotations).
double rms(const std::vector<MeasurementResidual>& residuals, bool after, bool rotation) {
  double sum = 0.0;
  std::size_t rows = 0;
  for (const MeasurementResidual& r : residuals) {
    if (rotation && !r.measurement.has_orientation) continue;
    sum += rotation ? (after ? r.rotation_after : r.rotation_before).squaredNorm() : (after ? r.after : r.before).squaredNorm();
    ++rows;
  }
  return rows == 0 ? 0.0 : std::sqrt(sum / (3.0 * static_cast<double>(rows)));
}

double chi_quantile(double degrees_of_freedom) {
  return std::sqrt(boost::math::quantile(boost::math::chi_squared(degrees_of_freedom), 0.999));
}

core::Vec3 rotation_error(const Measurement& m, const PosePrediction& prediction) {
  if (!m.has_orientation) return core::Vec3::Zero();
  return core::rotation_log(core::rotation_from_rpy(m.rpy).transpose() * prediction.pose().R);
}

void fill_residuals(const Campaign& nominal, const Campaign& fitted, CalibrationResult* out) {
  out->outlier_threshold = chi_quantile(3.0);
  out->outlier_threshold_oriented = chi_quantile(6.0);
  for (std::size_t i = 0; i < fitted.used.size(); ++i) {
    const Measurement& m = fitted.used[i];
    MeasurementResidual r{m.row, m, nominal.predictions[i].pose().p - m.measured, fitted.predictions[i].pose().p - m.measured,
                          rotation_error(m, nominal.predictions[i]), rotation_error(m, fitted.predictions[i])};
    const double rotation = m.has_orientation ? (r.rotation_after / m.sigma_rotation).squaredNorm() : 0.0;
    r.normalised = std::sqrt((r.after / m.sigma).squaredNorm() + rotation);
    r.outlier = r.normalised > (m.has_orientation ? out->outlier_threshold_oriented : out->outlier_threshold);
    out->oriented += m.has_orientation ? 1 : 0;
    out->residuals.push_back(r);
  }
  out->rms_before = rms(out->residuals, false, false);
  out->rms_after = rms(out->residuals, true, false);
  out->rms_rotation_before = rms(out->residuals, false, true);
  out->rms_rotation_after = rms(out->residuals, true, true);
}

// Identifiability, covariance and estimates at the solution of the last round.
void finish_fit(const CalibrationParameters& parameters, const FitContext& context, const FitOptions& fit,
                const std::vector<double>& z, FitProblem* problem, CalibrationResult* out) {
  Eigen::VectorXd r;
  Eigen::MatrixXd J;
  if (!problem->evaluate(&r, &J)) throw std::runtime_error("the model's derivatives fail at the estimate");
  out->identifiability = analyse_identifiability(J, context.scale, parameters.parameters(), fit.rank_tolerance);
  Eigen::MatrixXd covariance_z;
  if (!problem->covariance(parameters.size() - out->identifiability.rank, &covariance_z)) {
    throw std::runtime_error("ceres::Covariance failed at the estimate");
  }
  fill_parameters(parameters, context, z, covariance_z, identifiable_parameters(out->identifiability, parameters.size()), out);
}

}  // namespace

CalibrationResult calibrate(const core::Robot& nominal, const core::EvaluationOptions& options,
                            const std::vector<Measurement>& measurements, const CalibrationParameters& parameters,
                            const FitOptions& fit) {
  require_enough(measurements, parameters.size(), "the file's");
  for (const Measurement& m : measurements) {
    if (m.has_orientation && !nominal.rigid_platform()) {
      throw std::invalid_argument(fmt::format("measurement {} has an orientation, but {}'s platform is a point mass", m.row, nominal.name));
    }
  }
  const Campaign at_nominal = predict_campaign(nominal, options, measurements);
  require_enough(at_nominal.used, parameters.size(), "the nominal model holds an equilibrium for");
  std::vector<double> scale;
  for (const CalibrationParameter& p : parameters.parameters()) scale.push_back(p.scale);
  FitContext context{&parameters, options, parameters.nominal_values(), scale};
  scale_to_unit_columns(at_nominal, &context, fit);

  CalibrationResult out;
  out.loss = fit.loss;
  out.excluded = at_nominal.excluded;
  Campaign campaign = at_nominal;
  std::vector<double> z(scale.size(), 0.0);
  // A first round under a Cauchy loss, so that rows the nominal model is far from (a cable
  // slack in the model and taut on the robot) do not hold the fit in a local minimum; then
  // the round with the asked loss from its estimate.
  for (const bool start : {true, false}) {
    FitOptions round_fit = fit;
    if (start) round_fit.loss = {RobustLoss::Kind::kCauchy, kStartCauchy};
    auto problem = std::make_unique<FitProblem>(campaign, &context, round_fit, &z);
    const ceres::Solver::Summary summary = problem->solve(fit.max_iterations);
    out.iterations += static_cast<int>(summary.iterations.size());
    out.termination = summary.BriefReport();
    // finish_fit evaluates every block at z: the predictions are then the estimate's, not those of
    // a step Ceres tried last and rejected.
    if (!start) finish_fit(parameters, context, fit, z, problem.get(), &out);
    campaign.predictions = problem->predictions();
  }
  fill_residuals(at_nominal, campaign, &out);
  out.calibrated = parameters.robot_at(context.values(z.data()));
  return out;
}

}  // namespace cdpr::studies
