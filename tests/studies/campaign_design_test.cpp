// Designed measurement campaigns (studies/calibration/campaign_design.hpp): the exchange finds
// the analytic optimum of a straight-line fit, beats random designs on CDPR4 for D, A and E,
// and its predicted sigmas are what fits of simulated data report.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>

#include "core/robot/frame.hpp"
#include "core/robot/robot_file.hpp"
#include "studies/calibration/calibration_fit.hpp"
#include "studies/calibration/design_study.hpp"
#include "studies/calibration/measurement_simulation.hpp"
#include "studies/calibration/robot_perturbation.hpp"
#include "tests/sanitized.hpp"

using namespace cdpr;
using Catch::Matchers::Contains;

namespace {

const std::vector<std::string> kDesignIdentify = {"pulleys[*].x", "pulleys[*].y", "pulleys[*].z", "cables[*].length_offset",
                                         "cable.young_modulus[*]"};
const core::AxisBox kDesignBox{core::Vec3(-1.5, -1.5, 0.5), core::Vec3(1.5, 1.5, 3.0)};

// y = a + b t measured at t in [-1, 1]: one coordinate per candidate.
std::vector<studies::CandidatePose> line_candidates() {
  std::vector<studies::CandidatePose> out;
  for (int k = 0; k <= 20; ++k) {
    Eigen::MatrixXd J = Eigen::MatrixXd::Zero(3, 2);
    J(0, 0) = 1.0;
    J(0, 1) = -1.0 + 0.1 * k;
    out.push_back({core::Vec3(J(0, 1), 0, 0), J});
  }
  return out;
}

}  // namespace

TEST_CASE("Campaign design: the exchange finds a straight line's optimal design", "[studies][calibration]") {
  // Two distinct points for a line: the ends of the interval, for D, A and E alike.
  const std::vector<studies::CandidatePose> candidates = line_candidates();
  for (const studies::DesignCriterion c : {studies::DesignCriterion::kD, studies::DesignCriterion::kA, studies::DesignCriterion::kE}) {
    for (std::uint64_t seed = 1; seed <= 5; ++seed) {
      studies::ExchangeResult r = studies::exchange_design(candidates, 2, c, seed);
      std::sort(r.chosen.begin(), r.chosen.end());
      INFO(studies::to_string(c) << " seed " << seed);
      CHECK(r.chosen == std::vector<std::size_t>{0, 20});
    }
  }
  // D's value is log det M: with t = -1 and 1, M = diag(2, 2).
  CHECK(studies::exchange_design(candidates, 2, studies::DesignCriterion::kD, 1).criterion == Approx(std::log(4.0)).epsilon(1e-6));
}

TEST_CASE("Campaign design: 30 designed poses on CDPR4 beat the best of 20 random designs", "[studies][calibration]") {
  core::EvaluationOptions options;
  const core::Robot nominal = core::preset_robot("cdpr4");
  const studies::CalibrationParameters parameters(kDesignIdentify, nominal, options);
  for (const studies::DesignCriterion c : {studies::DesignCriterion::kD, studies::DesignCriterion::kA, studies::DesignCriterion::kE}) {
    studies::DesignRequest request{30, c, {}, 3, studies::sobol_poses(kDesignBox, test::sized<std::size_t>(600, 120)), kDesignBox};
    const studies::CampaignDesign d = studies::design_campaign(parameters, options, request);
    INFO(studies::to_string(c) << ": designed " << d.exchange.criterion << ", random best " << d.random_best << ", grid " << d.grid);
    REQUIRE(d.poses.size() == 30);
    REQUIRE(d.random.size() == 20);
    if (studies::larger_is_better(c)) {
      CHECK(d.exchange.criterion >= d.random_best);
      CHECK(d.exchange.criterion >= d.grid);
    } else {
      CHECK(d.exchange.criterion <= d.random_best);
      CHECK(d.exchange.criterion <= d.grid);
    }
  }
}

TEST_CASE("Campaign design: the predicted sigmas are what fits of simulated data report", "[studies][calibration]") {
  // The prediction is the information at the nominal robot: a truth near it (1 mm, 2 %) is met
  // within 20 %. CDPR3, whose information does not jump where CDPR4's changes set or slackens
  // a cable (docs/calibration.md).
  core::EvaluationOptions options;
  const core::Robot nominal = core::preset_robot("cdpr3");
  const studies::CalibrationParameters parameters(kDesignIdentify, nominal, options);
  const core::AxisBox box{core::Vec3(-0.9, -0.9, 0.5), core::Vec3(0.9, 0.9, 3.0)};
  studies::DesignRequest request{30, studies::DesignCriterion::kD, {}, 5, studies::sobol_poses(box, test::sized<std::size_t>(400, 100)), box};
  const studies::CampaignDesign d = studies::design_campaign(parameters, options, request);
  const core::Robot truth = studies::perturbed_robot(nominal, {0.001, 0.001, 0.02}, 77);
  const studies::SimulatedCampaign m = studies::simulate_measurements(truth, nominal, d.poses, options, studies::MeasurementNoise{}, 78);
  REQUIRE(m.measurements.size() == 30);
  const studies::CalibrationResult fit = studies::calibrate(nominal, options, m.measurements, parameters, {});
  for (std::size_t j = 0; j < fit.parameters.size(); ++j) {
    INFO(fit.parameters[j].parameter.name << ": fit " << fit.parameters[j].sigma << ", predicted " << d.predicted_sigma[j]);
    CHECK(std::abs(fit.parameters[j].sigma / d.predicted_sigma[j] - 1.0) < 0.2);
  }
}

TEST_CASE("Campaign design: bad requests are refused", "[studies][calibration]") {
  const std::vector<studies::CandidatePose> candidates = line_candidates();
  CHECK_THROWS_WITH(studies::exchange_design(candidates, 30, studies::DesignCriterion::kD, 1), Contains("21 here"));
  CHECK_THROWS_WITH(studies::parse_design_criterion("G"), Contains("expected D, A or E"));
  core::EvaluationOptions options;
  const core::Robot nominal = core::preset_robot("cdpr4");
  const studies::CalibrationParameters parameters(kDesignIdentify, nominal, options);
  studies::DesignRequest request{6, studies::DesignCriterion::kD, {}, 1, studies::sobol_poses(kDesignBox, 50), kDesignBox};
  CHECK_THROWS_WITH(studies::design_campaign(parameters, options, request), Contains("18 coordinates for 20 parameters"));
}

TEST_CASE("Campaign design: the default candidates' box is feasible and inside the frame", "[studies][calibration]") {
  for (const char* name : {"cdpr4", "cogiro"}) {
    const core::Robot robot = core::preset_robot(name);
    const core::EvaluationOptions options;
    double spacing = 0.0;
    const core::AxisBox box = studies::rw_max_candidate_box(robot, options, &spacing);
    INFO(name << ": spacing " << spacing);
    const core::Frame frame(robot);
    CHECK(spacing > 0.0);
    CHECK(((box.min - frame.box_min()).array() >= spacing - 1e-12).all());
    CHECK(((frame.box_max() - box.max).array() >= spacing - 1e-12).all());
    std::vector<core::Vec3> corners;
    for (int k = 0; k < 8; ++k) {
      corners.emplace_back((k & 1) ? box.max.x() : box.min.x(), (k & 2) ? box.max.y() : box.min.y(), (k & 4) ? box.max.z() : box.min.z());
    }
    CHECK(studies::feasible_poses(robot, options, corners).size() == 8);
    CHECK((box.max - box.min).prod() > 0.1 * (frame.box_max() - frame.box_min()).prod());
  }
}

TEST_CASE("Campaign design: a rigid platform's orientation rows in the exchange", "[studies][calibration]") {
  // CoGiRo with the orientation measured: 6 x P candidates; the exchange's 6 x 6 updates must
  // still beat random designs, and the orientation must add information to every parameter.
  const core::Robot robot = core::preset_robot("cogiro");
  const core::EvaluationOptions options;
  const studies::CalibrationParameters parameters({"cables[*].length_offset", "pulleys[*].z"}, robot, options);
  const core::AxisBox box{core::Vec3(-5.0, -4.5, 1.8), core::Vec3(0.5, -0.5, 3.8)};
  for (const studies::DesignCriterion c : {studies::DesignCriterion::kD, studies::DesignCriterion::kA, studies::DesignCriterion::kE}) {
    studies::DesignRequest oriented{8, c, {}, 2, studies::sobol_poses(box, test::sized<std::size_t>(150, 60)), box};
    const studies::CampaignDesign d = studies::design_campaign(parameters, options, oriented);
    INFO(studies::to_string(c) << ": designed " << d.exchange.criterion << ", best random " << d.random_best);
    const bool beaten = studies::larger_is_better(c) ? d.exchange.criterion < d.random_best : d.exchange.criterion > d.random_best;
    CHECK_FALSE(beaten);
    if (c != studies::DesignCriterion::kD) continue;
    studies::DesignRequest positions = oriented;
    positions.noise.orientation = false;
    const studies::CampaignDesign p = studies::design_campaign(parameters, options, positions);
    for (std::size_t j = 0; j < d.predicted_sigma.size(); ++j) CHECK(d.predicted_sigma[j] < p.predicted_sigma[j]);
  }
}
