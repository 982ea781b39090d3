// Simulated measurements (studies/calibration/measurement_simulation.hpp): without noise and
// with the truth as its own nominal, each measurement is the model's equilibrium of the
// standard command; the noise has the asked spread and depends only on its seed; the CSV
// readers name the file, the line and the column.
#include <catch2/catch.hpp>

#include <cmath>
#include <fstream>

#include "core/every_cable/every_cable_equilibrium.hpp"
#include "core/robot/robot_file.hpp"
#include "core/math/rotation.hpp"
#include "studies/calibration/measurement_simulation.hpp"
#include "studies/numeric_csv.hpp"
#include "tests/temp_dir.hpp"

using namespace cdpr;
using Catch::Matchers::Contains;

namespace {

std::vector<core::Vec3> grid_poses() {
  std::vector<core::Vec3> poses;
  for (double x = -1.5; x <= 1.5 + 1e-9; x += 0.5) {
    for (double y = -1.5; y <= 1.5 + 1e-9; y += 0.5) {
      for (double z = 1.0; z <= 3.0 + 1e-9; z += 0.5) poses.emplace_back(x, y, z);
    }
  }
  return poses;
}

}  // namespace

TEST_CASE("Measurement simulation: noiseless, the truth measures its own standard equilibrium", "[studies][calibration]") {
  const core::Robot robot = core::preset_robot("cdpr4");
  core::EvaluationOptions options;
  const std::vector<core::Vec3> poses = grid_poses();
  const studies::SimulatedCampaign best3 = studies::simulate_measurements(robot, robot, poses, options, studies::MeasurementNoise{0.0}, 1);
  REQUIRE(best3.measurements.size() + best3.skipped.size() == poses.size());
  CHECK(best3.measurements.size() > 200);
  for (const studies::Measurement& m : best3.measurements) {
    const core::PointResult r = core::evaluate_point(robot, m.p_des, options);
    REQUIRE(r.feasible());
    CHECK(m.measured == r.chosen().p);
  }
  options.model.cables = core::CableModel::kAll;
  const studies::SimulatedCampaign all = studies::simulate_measurements(robot, robot, poses, options, studies::MeasurementNoise{0.0}, 1);
  for (const studies::Measurement& m : all.measurements) CHECK((m.measured - core::solve_every_cable(robot, m.p_des, options).p).norm() <= 1e-12);
  // A truth with longer cables than its nominal hangs lower.
  core::Robot longer = robot;
  longer.cable_length_offset.assign(4, 0.01);
  const studies::SimulatedCampaign low = studies::simulate_measurements(longer, robot, poses, options, studies::MeasurementNoise{0.0}, 1);
  REQUIRE(low.measurements.size() == all.measurements.size());
  for (std::size_t i = 0; i < low.measurements.size(); ++i) {
    REQUIRE(low.measurements[i].row == all.measurements[i].row);
    CHECK(low.measurements[i].measured.z() < all.measurements[i].measured.z() - 0.005);
  }
}

TEST_CASE("Measurement simulation: the noise has the asked spread and depends on its seed only", "[studies][calibration]") {
  const core::Robot robot = core::preset_robot("cdpr4");
  const std::vector<core::Vec3> poses = grid_poses();
  const studies::SimulatedCampaign clean = studies::simulate_measurements(robot, robot, poses, {}, studies::MeasurementNoise{0.0}, 7);
  const studies::SimulatedCampaign noisy = studies::simulate_measurements(robot, robot, poses, {}, studies::MeasurementNoise{1e-3}, 7);
  const studies::SimulatedCampaign again = studies::simulate_measurements(robot, robot, poses, {}, studies::MeasurementNoise{1e-3}, 7);
  const studies::SimulatedCampaign other = studies::simulate_measurements(robot, robot, poses, {}, studies::MeasurementNoise{1e-3}, 8);
  REQUIRE(noisy.measurements.size() == clean.measurements.size());
  double sum = 0.0, squares = 0.0;
  std::size_t n = 0;
  for (std::size_t i = 0; i < noisy.measurements.size(); ++i) {
    CHECK(again.measurements[i].measured == noisy.measurements[i].measured);
    CHECK(other.measurements[i].measured != noisy.measurements[i].measured);
    for (int k = 0; k < 3; ++k) {
      const double d = noisy.measurements[i].measured[k] - clean.measurements[i].measured[k];
      sum += d, squares += d * d, ++n;
    }
  }
  const double mean = sum / static_cast<double>(n);
  const double sd = std::sqrt(squares / static_cast<double>(n) - mean * mean);
  CHECK(std::abs(mean) < 3e-3 / std::sqrt(static_cast<double>(n)));
  CHECK(sd == Approx(1e-3).epsilon(0.1));
}

TEST_CASE("Measurement simulation: bad poses, files and noise are refused with where", "[studies][calibration]") {
  const core::Robot robot = core::preset_robot("cdpr4");
  CHECK_THROWS_WITH(studies::simulate_measurements(robot, robot, {core::Vec3(0, 0, 2), core::Vec3(0, 0, 9)}, {}, studies::MeasurementNoise{0.0}, 1),
                    Contains("pose 2: point z = 9 m is outside the frame"));
  CHECK_THROWS_WITH(studies::simulate_measurements(robot, robot, {core::Vec3(0, 0, 2)}, {}, studies::MeasurementNoise{-1.0}, 1), Contains("--noise = -1"));
  CHECK_THROWS_WITH(studies::parse_numeric_csv("x_des,y_des\n1,2\n3\n", "p.csv"), Contains("p.csv:3: 1 fields for the header's 2"));
  CHECK_THROWS_WITH(studies::parse_numeric_csv("x_des,y_des\n1,abc\n", "p.csv"), Contains("p.csv:2: column y_des") && Contains("abc"));
  CHECK_THROWS_WITH(studies::parse_numeric_csv("x_des\n", "p.csv"), Contains("no rows"));
  const test::TempDir dir;
  std::ofstream(dir.file("poses.csv")) << "# a comment\nx_des,z_des\n0,2\n";
  CHECK_THROWS_WITH(studies::read_desired_poses(dir.file("poses.csv")), Contains("no column y_des (columns: x_des, z_des)"));
}

TEST_CASE("Measurement simulation: the measurement file holds every command and measure at full precision",
          "[studies][calibration]") {
  const core::Robot robot = core::preset_robot("cdpr4");
  const studies::SimulatedCampaign c =
      studies::simulate_measurements(robot, robot, {core::Vec3(0.5, -0.3, 1.5), core::Vec3(-1, 0.5, 2.5)}, {}, studies::MeasurementNoise{1e-4}, 3);
  const test::TempDir dir;
  studies::write_measurements_csv(dir.file("m.csv"), c.measurements, 4);
  const studies::NumericTable t = studies::read_numeric_csv(dir.file("m.csv"));
  CHECK(t.columns == std::vector<std::string>{"x_des", "y_des", "z_des", "L0_1", "L0_2", "L0_3", "L0_4", "x", "y", "z", "sigma"});
  REQUIRE(t.rows.size() == 2);
  CHECK(t.rows[1][t.require("z")] == c.measurements[1].measured.z());
  CHECK(t.rows[0][t.require("L0_3")] == c.measurements[0].commanded[2]);
}

TEST_CASE("Measurement simulation: a rigid platform's orientation noise, its file and its refusals", "[studies][calibration]") {
  const core::Robot robot = core::preset_robot("cogiro");
  std::vector<core::Vec3> poses;
  for (int i = 0; i < 60; ++i) poses.emplace_back(-4.0 + 0.06 * i, -3.0 + 0.04 * i, 2.0 + 0.02 * i);
  const studies::SimulatedCampaign clean = studies::simulate_measurements(robot, robot, poses, {}, {1e-3, 0.0, true}, 5);
  const studies::SimulatedCampaign noisy = studies::simulate_measurements(robot, robot, poses, {}, {1e-3, 1e-3, true}, 5);
  const studies::SimulatedCampaign positions = studies::simulate_measurements(robot, robot, poses, {}, {1e-3, 1e-3, false}, 5);
  REQUIRE(noisy.measurements.size() == clean.measurements.size());
  REQUIRE(positions.measurements.size() == clean.measurements.size());
  double sum = 0.0;
  for (std::size_t i = 0; i < noisy.measurements.size(); ++i) {
    const studies::Measurement &a = clean.measurements[i], &b = noisy.measurements[i];
    CHECK(b.has_orientation);
    CHECK_FALSE(positions.measurements[i].has_orientation);
    CHECK(b.measured == a.measured);  // the rotation's draws come after the position's
    CHECK(positions.measurements[i].measured == a.measured);
    sum += core::rotation_log(core::rotation_from_rpy(a.rpy).transpose() * core::rotation_from_rpy(b.rpy)).squaredNorm();
  }
  const double spread = std::sqrt(sum / (3.0 * static_cast<double>(noisy.measurements.size())));
  CHECK(spread > 0.8e-3);  // 180 draws of N(0, 1e-3^2)
  CHECK(spread < 1.2e-3);

  // The file holds the orientation at full precision and reads back; refusals name the row.
  const test::TempDir dir;
  studies::write_measurements_csv(dir.file("m.csv"), noisy.measurements, 8);
  const std::vector<studies::Measurement> back = studies::read_measurements(dir.file("m.csv"), robot, {}, {});
  REQUIRE(back.size() == noisy.measurements.size());
  CHECK(back[3].rpy == noisy.measurements[3].rpy);
  CHECK(back[3].sigma_rotation == 1e-3);
  std::vector<studies::Measurement> mixed = noisy.measurements;
  mixed[1].has_orientation = false;
  CHECK_THROWS_WITH(studies::write_measurements_csv(dir.file("mixed.csv"), mixed, 8), Contains("some measurements have an orientation"));
  const auto write = [&](const std::string& name, const std::string& text) {
    std::ofstream(dir.file(name)) << text;
    return dir.file(name);
  };
  const std::string head = "x_des,y_des,z_des,x,y,z,roll,pitch,yaw,sigma_rot\n";
  CHECK_THROWS_WITH(studies::read_measurements(write("s.csv", head + "-3,-3,2,-3,-3,2,0,0,0,0\n"), robot, {}, {}),
                    Contains("s.csv:2: sigma_rot = 0 rad"));
  CHECK_THROWS_WITH(studies::read_measurements(write("p.csv", head + "-3,-3,2,-3,-3,2,0,1.5707963267948966,0,1e-4\n"), robot, {}, {}),
                    Contains("p.csv:2: roll,pitch,yaw") && Contains("pitch"));
  CHECK_THROWS_WITH(studies::read_measurements(write("n.csv", head + "-3,-3,2,-3,-3,2,nan,0,0,1e-4\n"), robot, {}, {}),
                    Contains("n.csv"));
  CHECK_THROWS_WITH(studies::read_measurements(write("o.csv", "x_des,y_des,z_des,x,y,z,sigma_rot\n-3,-3,2,-3,-3,2,1e-4\n"), robot, {}, {}),
                    Contains("sigma_rot column without roll,pitch,yaw"));
  // Ignored on request: a fit of the positions alone.
  CHECK_FALSE(studies::read_measurements(dir.file("m.csv"), robot, {}, {1e-4, 1e-4, true}).front().has_orientation);
}
