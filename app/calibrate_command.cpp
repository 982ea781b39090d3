#include "app/calibrate_command.hpp"

#include <fmt/format.h>
#include <fmt/ostream.h>

#include <memory>

#include "app/model_flags.hpp"
#include "core/model_serialisation.hpp"
#include "core/robot_file.hpp"
#include "studies/calibration/calibration_output.hpp"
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
  studies::write_measurements_csv(flags.out, c.measurements, truth.cable_count(), truth.rigid_platform());
  fmt::print(out, "{} of {} poses measured (noise {:g} m, seed {}), written to {}\n", c.measurements.size(), poses.size(),
             flags.noise, flags.seed, flags.out);
  for (const auto& [row, status] : c.skipped) {
    fmt::print(out, "  pose {}: not measured, the true robot's equilibrium is {}\n", row, core::to_string(status));
  }
  return 0;
}

struct FitFlags {
  ModelFlags model;  ///< --robot: the nominal robot
  std::string measurements;
  std::vector<std::string> identify;
  std::string out;
  std::string loss = "none";
  double sigma = 1e-4;
};

int run_fit(const FitFlags& flags, std::ostream& out) {
  const core::Robot nominal = flags.model.robot_model();
  const core::EvaluationOptions options = flags.model.evaluation_options();
  const studies::FitOptions fit{studies::parse_loss(flags.loss)};
  const studies::CalibrationParameters parameters(studies::split_identify_list(flags.identify), nominal, options);
  const std::vector<studies::Measurement> m = studies::read_measurements(flags.measurements, nominal, options, flags.sigma);
  const studies::CalibrationResult r = studies::calibrate(nominal, options, m, parameters, fit);
  const studies::CalibrationSource source{flags.model.robot, flags.measurements, nlohmann::json::parse(core::options_to_json(options))};
  studies::write_calibration(flags.out, r, source);
  fmt::print(out, "{} parameters from {} measurements ({} excluded): residual RMS {:.4f} mm -> {:.4f} mm; rank {} of {}\n",
             r.parameters.size(), r.residuals.size(), r.excluded.size(), 1e3 * r.rms_before, 1e3 * r.rms_after,
             r.identifiability.rank, r.parameters.size());
  for (const studies::FittedParameter& p : r.parameters) {
    fmt::print(out, "  {:<28} {:>14.8g} -> {:>14.8g} +- {:.3g} {}{}\n", p.parameter.name, p.parameter.nominal, p.estimate,
               p.sigma, p.parameter.unit, p.identifiable ? "" : "  (not identifiable)");
  }
  for (const studies::ParameterCombination& c : r.identifiability.combinations) fmt::print(out, "  not identifiable: {}\n", c.text);
  std::size_t outliers = 0;
  for (const studies::MeasurementResidual& x : r.residuals) outliers += x.outlier ? 1 : 0;
  if (outliers > 0) fmt::print(out, "  {} outlier(s), listed in {}/summary.json\n", outliers, flags.out);
  fmt::print(out, "written to {}/ (calibrated_robot.json, summary.json, residuals.csv, report.md)\n", flags.out);
  return 0;
}

CLI::App* add_fit(CLI::App* calibrate, const std::shared_ptr<FitFlags>& flags) {
  CLI::App* fit = calibrate->add_subcommand(
      "fit", "identify robot parameters from measured poses (ceres::Problem, derivatives by the implicit function theorem)");
  flags->model.add_to(*fit);
  fit->add_option("--measurements", flags->measurements,
                  "CSV: x_des,y_des,z_des or L0_1..L0_m, and the measured x,y,z; optionally sigma (m)")->required();
  fit->add_option("--identify", flags->identify,
                  "parameters to identify, comma-separated registry names; [*] for every cable (pulleys[*].x, "
                  "cables[*].length_offset, cable.young_modulus[*], platform.mass, ...)")->required();
  fit->add_option("--out", flags->out, "output directory")->required();
  fit->add_option("--loss", flags->loss, "none, huber:DELTA or cauchy:DELTA (DELTA in standard deviations)")->capture_default_str();
  fit->add_option("--sigma", flags->sigma, "standard deviation of rows without a sigma column, m")
      ->check(CLI::PositiveNumber)->capture_default_str();
  return fit;
}

}  // namespace

std::function<int(std::ostream& out)> add_calibrate_command(CLI::App& app) {
  CLI::App* calibrate = app.add_subcommand("calibrate", "measurement campaigns: fit robot parameters to measured poses, "
                                                        "simulate measurements of a true robot");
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
  auto fit_flags = std::make_shared<FitFlags>();
  CLI::App* fit = add_fit(calibrate, fit_flags);
  return [flags, simulate, fit_flags, fit](std::ostream& out) {
    if (*fit) return run_fit(*fit_flags, out);
    return *simulate ? run_simulate(*flags, out) : -1;
  };
}

}  // namespace cdpr::app
