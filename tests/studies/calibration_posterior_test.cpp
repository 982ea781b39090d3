// Robots drawn from a calibration's estimate and covariance (studies/calibration/
// calibration_posterior.hpp): their spread and correlation are the covariance's, across units
// from m to Pa; a folder that is not a fit's is refused with the file.
#include <catch2/catch.hpp>

#include <cmath>

#include "core/model/parameters.hpp"
#include "studies/calibration/calibration_posterior.hpp"
#include "tests/temp_dir.hpp"

using namespace cdpr;
using Catch::Matchers::Contains;

TEST_CASE("Calibration posterior: the draws have the covariance's spread and correlation", "[studies][calibration]") {
  studies::CalibrationPosterior posterior;
  posterior.calibrated = core::preset_robot("cdpr4");
  posterior.names = {"pulleys[1].x", "cable.young_modulus[2]"};
  posterior.estimate = {-2.5, 102.2e9};
  const double sx = 2e-4, sE = 5e8, rho = 0.6;  // m, Pa
  posterior.covariance.resize(2, 2);
  posterior.covariance << sx * sx, rho * sx * sE, rho * sx * sE, sE * sE;
  const core::EvaluationOptions options;
  const int n = 4000;
  const std::vector<core::Robot> robots = studies::posterior_robots(posterior, options, n, 9);
  REQUIRE(robots.size() == static_cast<std::size_t>(n));
  double mx = 0, mE = 0, vx = 0, vE = 0, cxE = 0;
  for (const core::Robot& r : robots) {
    mx += r.pulleys[0].x() / n;
    mE += r.young_modulus(1) / n;
  }
  for (const core::Robot& r : robots) {
    const double dx = r.pulleys[0].x() - mx, dE = r.young_modulus(1) - mE;
    vx += dx * dx / (n - 1);
    vE += dE * dE / (n - 1);
    cxE += dx * dE / (n - 1);
    CHECK(r.winches[0].x() == r.pulleys[0].x());  // the winch follows its pulley
  }
  CHECK(std::abs(mx + 2.5) < 4 * sx / std::sqrt(n));
  CHECK(std::abs(mE - 102.2e9) < 4 * sE / std::sqrt(n));
  CHECK(std::sqrt(vx) == Approx(sx).epsilon(0.05));
  CHECK(std::sqrt(vE) == Approx(sE).epsilon(0.05));
  CHECK(cxE / std::sqrt(vx * vE) == Approx(rho).margin(0.05));
  // The same seed, the same robots.
  CHECK(studies::posterior_robots(posterior, options, 3, 9)[2].pulleys[0] == robots[2].pulleys[0]);
}

TEST_CASE("Calibration posterior: a folder without a fit is refused with the file", "[studies][calibration]") {
  const test::TempDir dir;
  CHECK_THROWS_WITH(studies::read_calibration(dir.path().string()), Contains("calibrated_robot.json"));
}
