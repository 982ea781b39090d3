// Calibration (studies/calibration/calibration_fit.hpp): round trips from perturbed true
// robots, the coverage of the intervals over many seeded campaigns, non-identifiable
// combinations named, outliers, and bad input refused with the row or the name.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <fstream>

#include "core/robot/random_points.hpp"
#include "core/rigid/rigid_equilibrium.hpp"
#include "studies/calibration/calibration_fit.hpp"
#include "studies/calibration/measurement_simulation.hpp"
#include "studies/calibration/robot_perturbation.hpp"
#include "tests/sanitized.hpp"
#include "tests/temp_dir.hpp"

using namespace cdpr;
using Catch::Matchers::Contains;

namespace {

constexpr double kNoise = 1e-4;  // m
const std::vector<std::string> kItem5 = {"pulleys[*].x", "pulleys[*].y", "pulleys[*].z", "cables[*].length_offset",
                                         "cable.young_modulus[*]"};
const studies::Perturbation kItem5Truth{0.005, 0.010, 0.20};

// `count` desired poses uniform in the box (-a, -a, 0.5):(a, a, 3), from `seed`; a = 1.5 m
// for CDPR4, 0.9 m (inside the inscribed circle) for CDPR3.
std::vector<core::Vec3> campaign_poses(int count, std::uint64_t seed, double a = 1.5) {
  std::vector<core::Vec3> poses;
  for (int i = 0; i < count; ++i) {
    const auto u = [&](std::uint64_t k) { return core::keyed_uniform(seed, static_cast<std::uint64_t>(i), k); };
    poses.emplace_back(a * (2.0 * u(0) - 1.0), a * (2.0 * u(1) - 1.0), 0.5 + 2.5 * u(2));
  }
  return poses;
}

// The first `count` measurements of a campaign over random poses, where every cable of the
// truth pulls with at least `min_tension` (every cable's model).
std::vector<studies::Measurement> measure(const core::Robot& truth, const core::Robot& nominal, core::EvaluationOptions options,
                                          int count, std::uint64_t seed, double min_tension = 0.0) {
  options.model.min_tension = min_tension;
  const double a = nominal.cable_count() == 3 ? 0.9 : 1.5;
  studies::SimulatedCampaign m = studies::simulate_measurements(truth, nominal, campaign_poses(2 * count, seed, a), options, studies::MeasurementNoise{kNoise}, seed + 1);
  REQUIRE(m.measurements.size() >= static_cast<std::size_t>(count));
  m.measurements.resize(static_cast<std::size_t>(count));
  return m.measurements;
}

struct Campaign {
  core::Robot truth;
  studies::CalibrationResult fit;
};

struct CampaignSpec {
  std::string robot = "cdpr4";
  int poses = 30;
  std::vector<std::string> identify = kItem5;
  studies::Perturbation truth = kItem5Truth;
  double min_tension = 0.0;  ///< N: measure where every cable of the truth pulls with this
};

Campaign run_campaign(const core::EvaluationOptions& options, std::uint64_t seed, const CampaignSpec& spec = {}) {
  const core::Robot nominal = core::preset_robot(spec.robot);
  // Three streams of one seed: the truth, the poses and the noise must not share draws.
  Campaign c{studies::perturbed_robot(nominal, spec.truth, 3 * seed), {}};
  const std::vector<studies::Measurement> m = measure(c.truth, nominal, options, spec.poses, 3 * seed + 1, spec.min_tension);
  const std::vector<std::string>& identify = spec.identify;
  const studies::CalibrationParameters parameters(identify, nominal, options);
  c.fit = studies::calibrate(nominal, options, m, parameters, studies::FitOptions{});
  return c;
}

double truth_of(const Campaign& c, const studies::FittedParameter& p) {
  return core::Parameter(p.parameter.name, c.truth.cable_count()).value(c.truth, core::EvaluationOptions{});
}

}  // namespace

TEST_CASE("Calibration round trip: item 5's true robot, 30 poses at 0.1 mm", "[studies][calibration]") {
  for (const core::CableModel cables : {core::CableModel::kBest3, core::CableModel::kAll}) {
    core::EvaluationOptions options;
    options.model.cables = cables;
    const Campaign c = run_campaign(options, 3);
    INFO("model " << core::to_string(cables) << ", " << c.fit.termination);
    REQUIRE(c.fit.parameters.size() == 20);
    CHECK(c.fit.identifiability.rank == 20);
    CHECK(c.fit.rms_before > 20 * kNoise);
    // 90 coordinates, 20 parameters: least squares leaves an RMS of the noise times sqrt(70 / 90).
    CHECK(std::abs(c.fit.rms_after / (kNoise * std::sqrt(70.0 / 90.0)) - 1.0) < 0.2);
    for (const studies::FittedParameter& p : c.fit.parameters) {
      INFO(p.parameter.name << ": estimate " << p.estimate << ", truth " << truth_of(c, p) << ", sigma " << p.sigma);
      CHECK(std::isfinite(p.sigma));
      CHECK(std::abs(p.estimate - truth_of(c, p)) < 3.0 * p.sigma);
    }
  }
}

TEST_CASE("Calibration round trip: item 5's true robot, 60 poses at 0.1 mm, the residual RMS within 20 % of the noise", "[studies][calibration]") {
  // The criterion taken literally: 180 coordinates for 20 parameters leave an RMS of
  // sqrt(160 / 180) = 0.94 of the noise; 30 poses (above) leave 0.88 of it, too near 0.8.
  for (const core::CableModel cables : {core::CableModel::kBest3, core::CableModel::kAll}) {
    core::EvaluationOptions options;
    options.model.cables = cables;
    const Campaign c = run_campaign(options, 3, {"cdpr4", 60});
    INFO("model " << core::to_string(cables) << ", " << c.fit.termination << ", RMS / noise " << c.fit.rms_after / kNoise);
    CHECK(c.fit.identifiability.rank == 20);
    CHECK(std::abs(c.fit.rms_after / kNoise - 1.0) < 0.2);
    for (const studies::FittedParameter& p : c.fit.parameters) {
      INFO(p.parameter.name << ": estimate " << p.estimate << ", truth " << truth_of(c, p) << ", sigma " << p.sigma);
      CHECK(std::abs(p.estimate - truth_of(c, p)) < 3.0 * p.sigma);
    }
  }
}

TEST_CASE("Calibration coverage: the 95 % intervals over seeded campaigns", "[studies][calibration]") {
  // CDPR3, whose model is smooth in the parameters (one set, no slack cable), with item 5's
  // truth: each campaign a new truth, new poses and new noise; 200 campaigns x 15 parameters
  // in an ordinary build. (CDPR4's sets and slack cables make its fit piecewise smooth:
  // docs/calibration.md gives the share of campaigns that end in another minimum there.)
  const int campaigns = test::sized(200, 8);
  const CampaignSpec spec{"cdpr3", 30, kItem5, kItem5Truth, 0.0};
  const core::EvaluationOptions options;
  int inside = 0, total = 0;
  for (int k = 0; k < campaigns; ++k) {
    const Campaign c = run_campaign(options, 1000 + static_cast<std::uint64_t>(k), spec);
    for (const studies::FittedParameter& p : c.fit.parameters) {
      inside += std::abs(p.estimate - truth_of(c, p)) <= 1.96 * p.sigma ? 1 : 0;
      ++total;
    }
  }
  const double share = static_cast<double>(inside) / total;
  WARN("coverage of the 1.96 sigma intervals: " << inside << " of " << total << " = " << share);
  if (test::kSanitized) {
    CHECK(share > 0.8);  // 160 intervals: the band below is for the ordinary build's 4000
  } else {
    CHECK(share >= 0.92);
    CHECK(share <= 0.98);
  }
}

TEST_CASE("Calibration: a combination the measurements cannot see is named, without NaN", "[studies][calibration]") {
  // The pose depends on the mass and E only through M g / (E S): any M with E in proportion fits.
  core::EvaluationOptions options;
  const Campaign c = run_campaign(options, 5, {"cdpr4", 12, {"platform_mass", "cable.young_modulus"}});
  CHECK(c.fit.identifiability.rank == 1);
  REQUIRE(c.fit.identifiability.combinations.size() == 1);
  const studies::ParameterCombination& combination = c.fit.identifiability.combinations.front();
  CHECK(combination.terms.size() == 2);
  CHECK_THAT(combination.text, Contains("platform_mass") && Contains("cable.young_modulus"));
  // Moving M by d and E by E/M d keeps M / E: the coefficient is E / M (Pa per kg), at the estimate.
  const double ratio = c.fit.parameters[1].estimate / c.fit.parameters[0].estimate;
  const bool mass_first = combination.terms[0].first == "platform_mass";
  CHECK(combination.terms[1].second == Approx(mass_first ? ratio : 1.0 / ratio).epsilon(1e-4));
  for (const studies::FittedParameter& p : c.fit.parameters) {
    CHECK_FALSE(p.identifiable);
    CHECK(std::isfinite(p.sigma));
  }
  CHECK(c.fit.covariance.allFinite());
  CHECK(c.fit.correlation.allFinite());
}

TEST_CASE("Calibration: an outlier is flagged, and a robust loss keeps the fit", "[studies][calibration]") {
  const core::Robot nominal = core::preset_robot("cdpr4");
  core::EvaluationOptions options;
  options.model.cables = core::CableModel::kAll;
  const core::Robot truth = studies::perturbed_robot(nominal, kItem5Truth, 21);
  std::vector<studies::Measurement> m = measure(truth, nominal, options, 30, 22);
  m[4].measured.z() += 0.005;  // a 5 mm blunder on row 5
  const studies::CalibrationParameters parameters(kItem5, nominal, options);
  for (const char* loss : {"none", "cauchy:2"}) {
    const studies::CalibrationResult r = studies::calibrate(nominal, options, m, parameters, {studies::parse_loss(loss)});
    INFO(loss);
    std::vector<std::size_t> outliers;
    for (const studies::MeasurementResidual& x : r.residuals) {
      if (x.outlier) outliers.push_back(x.row);
    }
    // Least squares spreads the blunder over its neighbours; the robust loss isolates it.
    if (std::string(loss) == "none") {
      CHECK(std::find(outliers.begin(), outliers.end(), 5) != outliers.end());
      continue;
    }
    CHECK(outliers == std::vector<std::size_t>{5});
    for (const studies::FittedParameter& p : r.parameters) {
      INFO(p.parameter.name);
      CHECK(std::abs(p.estimate - core::Parameter(p.parameter.name, 4).value(truth, options)) < 3.0 * p.sigma);
    }
  }
}

TEST_CASE("Calibration: bad input is refused with the row or the name", "[studies][calibration]") {
  const core::Robot nominal = core::preset_robot("cdpr4");
  const core::EvaluationOptions options;
  CHECK_THROWS_WITH(studies::CalibrationParameters({"pulleys[*].w"}, nominal, options), Contains("unknown parameter \"pulleys[1].w\""));
  CHECK_THROWS_WITH(studies::CalibrationParameters({"pulley.joint"}, nominal, options), Contains("categorical"));
  CHECK_THROWS_WITH(studies::CalibrationParameters({"model.min_tension"}, nominal, options), Contains("model option"));
  CHECK_THROWS_WITH(studies::CalibrationParameters({"pulleys[1].x", "pulleys[*].x"}, nominal, options), Contains("named twice"));
  CHECK_THROWS_WITH(studies::CalibrationParameters({"frame.scale"}, nominal, options), Contains("a factor"));
  CHECK(studies::split_identify_list({" pulleys[*].x, cables[*].length_offset ", "gravity"}) ==
        std::vector<std::string>{"pulleys[*].x", "cables[*].length_offset", "gravity"});
  CHECK_THROWS_WITH(studies::parse_loss("huber"), Contains("huber:DELTA"));
  CHECK_THROWS_WITH(studies::parse_loss("cauchy:-1"), Contains("DELTA > 0"));

  const test::TempDir dir;
  const auto write = [&](const std::string& name, const std::string& text) {
    std::ofstream(dir.file(name)) << text;
    return dir.file(name);
  };
  const std::string outside = write("outside.csv", "x_des,y_des,z_des,x,y,z\n0,0,1,0,0,1.01\n3,0,1,3,0,1\n");
  CHECK_THROWS_WITH(studies::read_measurements(outside, nominal, options, {kNoise}), Contains("outside.csv:3") && Contains("x_des"));
  const std::string no_xyz = write("no_xyz.csv", "x_des,y_des,z_des,x,y\n0,0,1,0,0\n");
  CHECK_THROWS_WITH(studies::read_measurements(no_xyz, nominal, options, {kNoise}), Contains("no column z"));
  const std::string neither = write("neither.csv", "x,y,z\n0,0,1\n");
  CHECK_THROWS_WITH(studies::read_measurements(neither, nominal, options, {kNoise}), Contains("x_des,y_des,z_des") && Contains("L0_1..L0_4"));
  const std::string partial = write("partial.csv", "L0_1,L0_2,x,y,z\n5,5,0,0,1\n");
  CHECK_THROWS_WITH(studies::read_measurements(partial, nominal, options, {kNoise}), Contains("no column L0_3"));
  const std::string sigma = write("sigma.csv", "x_des,y_des,z_des,x,y,z,sigma\n0,0,1,0,0,1,0\n");
  CHECK_THROWS_WITH(studies::read_measurements(sigma, nominal, options, {kNoise}), Contains("sigma.csv:2: sigma = 0"));
  const std::string few = write("few.csv", "x_des,y_des,z_des,x,y,z\n0,0,1,0,0,0.99\n0.5,0,1,0.5,0,0.99\n");
  const std::vector<studies::Measurement> two = studies::read_measurements(few, nominal, options, {kNoise});
  const studies::CalibrationParameters seven({"pulleys[1].x", "pulleys[2].x", "pulleys[3].x", "pulleys[4].x", "pulleys[1].y",
                                              "pulleys[2].y", "pulleys[3].y"}, nominal, options);
  CHECK_THROWS_WITH(studies::calibrate(nominal, options, two, seven, {}), Contains("2 measurements give 6 coordinates for 7 parameters"));
  std::vector<studies::Measurement> oriented = two;
  oriented[1].has_orientation = true;
  oriented[1].sigma_rotation = 1e-4;
  const studies::CalibrationParameters one({"pulleys[1].x"}, nominal, options);
  CHECK_THROWS_WITH(studies::calibrate(nominal, options, oriented, one, {}), Contains("measurement 2 has an orientation") && Contains("point mass"));
  // A nominal pulley whose radius sits at its lever arm: the derivative's step is named.
  core::Robot tight = nominal;
  tight.pulley.radius = tight.pulley.lever_arm - 1e-7;
  const studies::CalibrationParameters radius({"pulleys[2].radius"}, tight, options);
  const std::vector<studies::Measurement> at_tight = measure(tight, tight, options, 3, 9);
  CHECK_THROWS_WITH(studies::calibrate(tight, options, at_tight, radius, {}),
                    Contains("pulleys[2].radius stepped by +0.0001 m") && Contains("lever arm"));
}
