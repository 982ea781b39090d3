// Calibration of a rigid platform (CoGiRo) with measured orientations: the orientation
// residual's derivatives against central differences of the residual itself, a round trip
// from item 5's perturbation with the anchors, what the orientation adds to the positions.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>

#include "core/robot/random_points.hpp"
#include "core/robot/robot_file.hpp"
#include "studies/calibration/calibration_fit.hpp"
#include "studies/calibration/measurement_cost.hpp"
#include "studies/calibration/measurement_simulation.hpp"
#include "studies/calibration/robot_perturbation.hpp"
#include "tests/sanitized.hpp"

using namespace cdpr;

namespace {

constexpr double kRigidNoise = 1e-4;  // m and rad
studies::Perturbation kRigidTruth{0.002, 0.002, 0.20};
const std::vector<std::string> kRigidItem5 = {"pulleys[*].x", "pulleys[*].y", "pulleys[*].z", "cables[*].length_offset",
                                              "cable.young_modulus[*]"};

// CoGiRo's common feasible box of the compensation study.
std::vector<core::Vec3> rigid_poses(int count, std::uint64_t seed) {
  const core::Vec3 lo(-5.54, -5.07, 1.76), hi(0.60, -0.15, 3.90);
  std::vector<core::Vec3> poses;
  for (int i = 0; i < count; ++i) {
    core::Vec3 p;
    for (int k = 0; k < 3; ++k) p[k] = lo[k] + (hi[k] - lo[k]) * core::keyed_uniform(seed, static_cast<std::uint64_t>(i), static_cast<std::uint64_t>(k));
    poses.push_back(p);
  }
  return poses;
}

struct RigidCampaign {
  core::Robot truth;
  std::vector<studies::Measurement> measurements;
};

RigidCampaign rigid_campaign(const core::Robot& nominal, int count, std::uint64_t seed, bool orientation, double min_tension = 0.0) {
  RigidCampaign c{studies::perturbed_robot(nominal, kRigidTruth, seed), {}};
  const studies::MeasurementNoise noise{kRigidNoise, kRigidNoise, orientation};
  core::EvaluationOptions options;
  options.model.min_tension = min_tension;
  studies::SimulatedCampaign m = studies::simulate_measurements(c.truth, nominal, rigid_poses(6 * count, seed + 1), options, noise, seed + 2);
  REQUIRE(m.measurements.size() >= static_cast<std::size_t>(count));
  m.measurements.resize(static_cast<std::size_t>(count));
  c.measurements = m.measurements;
  return c;
}

double truth_value(const core::Robot& truth, const studies::FittedParameter& p) {
  return core::Parameter(p.parameter.name, truth.cable_count()).value(truth, core::EvaluationOptions{});
}

}  // namespace

TEST_CASE("Rigid calibration: the orientation residual's Jacobian is its central differences", "[studies][calibration]") {
  const core::Robot nominal = core::preset_robot("cogiro");
  const core::EvaluationOptions options;
  const RigidCampaign c = rigid_campaign(nominal, 3, 11, true, 20.0);
  const studies::CalibrationParameters parameters({"pulleys[*].z", "platform.anchors[*].x", "cable.young_modulus[*]"}, nominal, options);
  std::vector<double> scale;
  for (const studies::CalibrationParameter& p : parameters.parameters()) scale.push_back(p.scale);
  const studies::FitContext context{&parameters, options, parameters.nominal_values(), scale};
  const int n = parameters.size();
  for (const studies::Measurement& m : c.measurements) {
    REQUIRE(m.has_orientation);
    core::SetStatus status = core::SetStatus::kNotConverged;
    const std::optional<studies::PosePrediction> prediction = studies::predict_pose(nominal, m, options, &status);
    REQUIRE(prediction);
    const studies::MeasurementCost cost(&context, *prediction, m);
    REQUIRE(cost.num_residuals() == 6);
    // Away from z = 0 (up to 5 mm and 0.5 % of E), where the prediction is not the measurement.
    std::vector<double> z(static_cast<std::size_t>(n));
    for (int j = 0; j < n; ++j) z[static_cast<std::size_t>(j)] = 0.005 * (2.0 * core::keyed_uniform(5, m.row, static_cast<std::uint64_t>(j)) - 1.0);
    std::vector<double> r(6), J(static_cast<std::size_t>(6 * n));
    const double* at[] = {z.data()};
    double* jacobians[] = {J.data()};
    REQUIRE(cost.Evaluate(at, r.data(), jacobians));
    for (int j = 0; j < n; ++j) {
      constexpr double h = 1e-5;
      std::vector<double> up = z, down = z, r_up(6), r_down(6);
      up[static_cast<std::size_t>(j)] += h;
      down[static_cast<std::size_t>(j)] -= h;
      const double* a_up[] = {up.data()};
      const double* a_down[] = {down.data()};
      REQUIRE(cost.Evaluate(a_up, r_up.data(), nullptr));
      REQUIRE(cost.Evaluate(a_down, r_down.data(), nullptr));
      double column_size = 0.0;  // the relative error is taken against the column's largest entry
      for (int k = 0; k < 6; ++k) column_size = std::max(column_size, std::abs(J[static_cast<std::size_t>(k * n + j)]));
      for (int k = 0; k < 6; ++k) {
        const double numeric = (r_up[static_cast<std::size_t>(k)] - r_down[static_cast<std::size_t>(k)]) / (2 * h);
        const double analytic = J[static_cast<std::size_t>(k * n + j)];
        INFO("row " << m.row << ", residual " << k << ", " << parameters.parameters()[static_cast<std::size_t>(j)].name);
        // The floor: 1e-9 m or rad of the solves' round-off (a slack cable's column is zero).
        CHECK(std::abs(numeric - analytic) <= 1e-6 * column_size + 1e-5);
      }
    }
  }
}

TEST_CASE("Rigid calibration round trip: CoGiRo with measured orientations", "[studies][calibration]") {
  // Item 5's parameters on CoGiRo, 30 poses at 0.1 mm and 0.1 mrad: 40 parameters from 180
  // coordinates. Pulleys and offsets within 2 mm (item 5's 5 and 10 mm leave a cable of the
  // eight slack at almost every pose: docs/calibration.md), measured where every cable pulls
  // with 20 N at least.
  const core::Robot nominal = core::preset_robot("cogiro");
  const core::EvaluationOptions options;
  const RigidCampaign c = rigid_campaign(nominal, 30, 21, true, 20.0);
  const studies::CalibrationParameters parameters(kRigidItem5, nominal, options);
  const studies::CalibrationResult fit = studies::calibrate(nominal, options, c.measurements, parameters, {});
  INFO(fit.termination);
  REQUIRE(fit.parameters.size() == 40);
  CHECK(fit.identifiability.rank == 40);
  CHECK(fit.oriented == 30);
  CHECK(fit.rms_before > 20 * kRigidNoise);
  CHECK(fit.rms_rotation_before > 5 * kRigidNoise);
  // The whitened residuals' RMS: sqrt((180 - 40) / 180) of one in least squares.
  double whitened = 0.0;
  for (const studies::MeasurementResidual& r : fit.residuals) whitened += r.normalised * r.normalised;
  whitened = std::sqrt(whitened / 180.0);
  CHECK(std::abs(whitened / std::sqrt(140.0 / 180.0) - 1.0) < 0.2);
  CHECK(fit.rms_rotation_after < 1.5 * kRigidNoise);
  for (const studies::FittedParameter& p : fit.parameters) {
    INFO(p.parameter.name << ": estimate " << p.estimate << ", truth " << truth_value(c.truth, p) << ", sigma " << p.sigma);
    CHECK(std::abs(p.estimate - truth_value(c.truth, p)) < 3.0 * p.sigma);
  }
}

TEST_CASE("Calibration with catenary cables: simulated with sag, fitted with sag, the truth within 3 sigma", "[studies][calibration]") {
  // The fit's predictions and derivatives solve the catenaries' balance, as the simulation does:
  // fitted with straight cables instead, the same measurements leave residuals of millimetres.
  core::Robot nominal = core::preset_robot("cogiro");
  nominal.cable.linear_mass = 0.3;
  core::EvaluationOptions options;
  options.model.cable_shape = core::CableShape::kCatenary;
  options.model.min_tension = 20.0;  // measured where every cable pulls, as the straight round trip
  const studies::Perturbation perturbation{0.002, 0.002, 0.0};
  const core::Robot truth = studies::perturbed_robot(nominal, perturbation, 31);
  const studies::MeasurementNoise noise{kRigidNoise, kRigidNoise, true};
  const std::size_t poses = test::sized<std::size_t>(30, 20);  // 120 coordinates for 32 parameters at least
  studies::SimulatedCampaign m = studies::simulate_measurements(truth, nominal, rigid_poses(60, 32), options, noise, 33);
  REQUIRE(m.measurements.size() >= poses);
  m.measurements.resize(poses);
  const std::vector<std::string> identified = {"pulleys[*].x", "pulleys[*].y", "pulleys[*].z", "cables[*].length_offset"};
  const studies::CalibrationParameters parameters(identified, nominal, options);
  const studies::CalibrationResult fit = studies::calibrate(nominal, options, m.measurements, parameters, {});
  INFO(fit.termination);
  REQUIRE(fit.parameters.size() == 32);
  CHECK(fit.excluded.empty());
  CHECK(fit.rms_before > 10 * kRigidNoise);
  CHECK(fit.rms_after < 1.3 * kRigidNoise);
  CHECK(fit.rms_after > 0.5 * kRigidNoise);
  for (const studies::FittedParameter& p : fit.parameters) {
    INFO(p.parameter.name << ": estimate " << p.estimate << ", truth " << truth_value(truth, p) << ", sigma " << p.sigma);
    CHECK(std::abs(p.estimate - truth_value(truth, p)) < 3.0 * p.sigma);
  }
  // The straight model cannot explain the sag: its best fit stays far above the noise.
  core::EvaluationOptions straight = options;
  straight.model.cable_shape = core::CableShape::kStraight;
  const studies::CalibrationParameters straight_parameters(identified, nominal, straight);
  const studies::CalibrationResult straight_fit = studies::calibrate(nominal, straight, m.measurements, straight_parameters, {});
  CHECK(straight_fit.rms_after > 5 * kRigidNoise);
}

TEST_CASE("Rigid calibration coverage over 40 CoGiRo campaigns (long: run by name)", "[.long][calibration]") {
  // About 3 minutes: not in the default run. 40 campaigns as in the round trip (a truth whose
  // cables all pull with 20 N at fewer than 30 of 180 poses is skipped and counted), each fitted
  // with and without its orientations; the share of the 95 % intervals holding the truth, and
  // how much smaller the orientation makes each sigma.
  const core::Robot nominal = core::preset_robot("cogiro");
  const core::EvaluationOptions options;
  const studies::CalibrationParameters parameters(kRigidItem5, nominal, options);
  int inside = 0, total = 0, used = 0, skipped = 0;
  std::vector<double> ratios;
  for (std::uint64_t seed = 200; used < 40; ++seed) {
    const core::Robot truth = studies::perturbed_robot(nominal, kRigidTruth, 3 * seed);
    core::EvaluationOptions measured;
    measured.model.min_tension = 20.0;
    studies::SimulatedCampaign m = studies::simulate_measurements(truth, nominal, rigid_poses(180, 3 * seed + 1), measured,
                                                                  {kRigidNoise, kRigidNoise, true}, 3 * seed + 2);
    if (m.measurements.size() < 30) {
      ++skipped;
      continue;
    }
    m.measurements.resize(30);
    ++used;
    const studies::CalibrationResult fit = studies::calibrate(nominal, options, m.measurements, parameters, {});
    for (studies::Measurement& x : m.measurements) x.has_orientation = false;
    const studies::CalibrationResult positions = studies::calibrate(nominal, options, m.measurements, parameters, {});
    for (std::size_t j = 0; j < fit.parameters.size(); ++j) {
      const studies::FittedParameter& p = fit.parameters[j];
      if (!p.identifiable) continue;
      inside += std::abs(p.estimate - truth_value(truth, p)) <= 1.96 * p.sigma ? 1 : 0;
      ++total;
      if (positions.parameters[j].identifiable) ratios.push_back(positions.parameters[j].sigma / p.sigma);
    }
  }
  std::sort(ratios.begin(), ratios.end());
  const auto quantile = [&](double q) { return ratios[static_cast<std::size_t>(q * static_cast<double>(ratios.size() - 1))]; };
  const double share = static_cast<double>(inside) / total;
  WARN("40 campaigns (" << skipped << " truths skipped): " << inside << " of " << total << " intervals = " << share
       << "; sigma without / with the orientation: 10 % " << quantile(0.1) << ", median " << quantile(0.5) << ", 90 % "
       << quantile(0.9));
  CHECK(share >= 0.92);
  CHECK(share <= 0.98);
}
