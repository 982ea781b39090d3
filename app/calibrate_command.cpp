#include "app/calibrate_command.hpp"

#include <fmt/format.h>
#include <fmt/ostream.h>

#include <memory>

#include "app/model_flags.hpp"
#include "core/robot_file.hpp"
#include "studies/calibration/measurement_simulation.hpp"

namespace cdpr::app {

namespace {

struct SimulateFlags {
  ModelFlags model;  ///< --robot: the true robot
  std::string nominal;
  std::string poses;
  std::string out;
  double noise = 1e-4;
  std::uint64_t seed = 1;
};

int run_simulate(const SimulateFlags& flags, std::ostream& out) {
  const core::Robot truth = flags.model.robot_model();
  const core::EvaluationOptions options = flags.model.evaluation_options();
  const core::Robot nominal = flags.nominal.empty() ? truth : core::robot_from_spec(flags.nominal);
  core::validate(nominal);
  const std::vector<core::Vec3> poses = studies::read_desired_poses(flags.poses);
  const studies::SimulatedCampaign c = studies::simulate_measurements(truth, nominal, poses, options, flags.noise, flags.seed);
  studies::write_measurements_csv(flags.out, c, truth.cable_count(), truth.rigid_platform());
  fmt::print(out, "{} of {} poses measured (noise {:g} m, seed {}), written to {}\n", c.measurements.size(), poses.size(),
             flags.noise, flags.seed, flags.out);
  for (const auto& [row, status] : c.skipped) {
    fmt::print(out, "  pose {}: not measured, the true robot's equilibrium is {}\n", row, core::to_string(status));
  }
  return 0;
}

}  // namespace

std::function<int(std::ostream& out)> add_calibrate_command(CLI::App& app) {
  CLI::App* calibrate = app.add_subcommand("calibrate", "measurement campaigns: simulate measurements of a true robot");
  calibrate->require_subcommand(1);
  auto flags = std::make_shared<SimulateFlags>();
  CLI::App* simulate = calibrate->add_subcommand(
      "simulate", "the measurement file a true robot (--robot) gives when the controller commands the standard lengths "
                  "of its nominal model (--nominal) at each pose of --poses, with Gaussian noise");
  flags->model.add_to(*simulate);
  simulate->add_option("--nominal", flags->nominal,
                       "the robot of the controller's standard model: preset or robot file (default: --robot itself)");
  simulate->add_option("--poses", flags->poses, "CSV with x_des,y_des,z_des (m), header required")->required();
  simulate->add_option("--out", flags->out, "measurement CSV to write")->required();
  simulate->add_option("--noise", flags->noise, "standard deviation of the measurement noise on each coordinate, m")
      ->check(CLI::NonNegativeNumber)->capture_default_str();
  simulate->add_option("--seed", flags->seed, "seed of the noise")->capture_default_str();
  return [flags, simulate](std::ostream& out) { return *simulate ? run_simulate(*flags, out) : -1; };
}

}  // namespace cdpr::app
