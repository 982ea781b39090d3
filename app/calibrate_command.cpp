#include "app/calibrate_command.hpp"

#include <fmt/format.h>
#include <fmt/ostream.h>

#include <memory>

#include "app/model_flags.hpp"
#include "core/model/model_serialisation.hpp"
#include "core/robot/robot_file.hpp"
#include "core/robot/frame.hpp"
#include "studies/output/html_report.hpp"
#include "studies/calibration/calibration_output.hpp"
#include "studies/calibration/design_study.hpp"
#include "studies/text_input.hpp"
#include "studies/calibration/measurement_simulation.hpp"

namespace cdpr::app {

namespace {

struct SimulateFlags {
  ModelFlags model;  ///< --robot: the true robot
  std::string nominal;
  std::string poses;
  std::string out;
  studies::MeasurementNoise noise;
  bool positions_only = false;
  std::uint64_t seed = 1;
};

int run_simulate(const SimulateFlags& flags, std::ostream& out) {
  const core::EquilibriumModel model = flags.model.equilibrium_model();  // combinations refused before any work
  const core::Robot& truth = model.robot();
  const core::EvaluationOptions& options = model.options();
  const core::Robot nominal = flags.nominal.empty() ? truth : core::robot_from_spec(flags.nominal);
  core::validate(nominal);
  const std::vector<core::Vec3> poses = studies::read_desired_poses(flags.poses);
  studies::MeasurementNoise noise = flags.noise;
  noise.orientation = !flags.positions_only;
  const studies::SimulatedCampaign c = studies::simulate_measurements(truth, nominal, poses, options, noise, flags.seed);
  studies::write_measurements_csv(flags.out, c.measurements, truth.cable_count());
  const bool oriented = truth.rigid_platform() && noise.orientation;
  fmt::print(out, "{} of {} poses measured (noise {:g} m{}, seed {}), written to {}\n", c.measurements.size(), poses.size(),
             noise.position, oriented ? fmt::format(" and {:g} rad on the orientation", noise.rotation) : "", flags.seed, flags.out);
  for (const auto& [row, status] : c.skipped) {
    fmt::print(out, "  pose {}: not measured, the true robot's equilibrium is {}\n", row, core::to_string(status));
  }
  return 0;
}

// A rigid platform's tracker: the orientation's noise, or none measured.
void add_orientation_flags(CLI::App* command, studies::MeasurementNoise* noise, bool* positions_only) {
  command->add_option("--noise-rotation", noise->rotation,
                      "rigid platforms: the tracker's standard deviation on each component of the orientation's rotation "
                      "vector, rad")->check(CLI::NonNegativeNumber)->capture_default_str();
  command->add_flag("--positions-only", *positions_only, "rigid platforms: the tracker measures the position only");
}

struct FitFlags {
  ModelFlags model;  ///< --robot: the nominal robot
  std::string measurements;
  std::vector<std::string> identify;
  std::string out;
  std::string loss = "none";
  studies::DefaultSigma sigma;
};

int run_fit(const FitFlags& flags, std::ostream& out) {
  const core::EquilibriumModel model = flags.model.equilibrium_model();  // combinations refused before any work
  const core::Robot& nominal = model.robot();
  const core::EvaluationOptions& options = model.options();
  const studies::FitOptions fit{studies::parse_loss(flags.loss)};
  const studies::CalibrationParameters parameters(studies::split_identify_list(flags.identify), nominal, options);
  const std::vector<studies::Measurement> m = studies::read_measurements(flags.measurements, nominal, options, flags.sigma);
  const studies::CalibrationResult r = studies::calibrate(nominal, options, m, parameters, fit);
  const studies::CalibrationSource source{flags.model.robot, flags.measurements, nlohmann::json::parse(core::options_to_json(options))};
  studies::write_calibration(flags.out, r, source);
  fmt::print(out, "{} parameters from {} measurements ({} excluded): residual RMS {:.4f} mm -> {:.4f} mm{}; rank {} of {}\n",
             r.parameters.size(), r.residuals.size(), r.excluded.size(), 1e3 * r.rms_before, 1e3 * r.rms_after,
             r.oriented == 0 ? "" : fmt::format(", orientation {:.4f} mrad -> {:.4f} mrad ({} rows)", 1e3 * r.rms_rotation_before,
                                                1e3 * r.rms_rotation_after, r.oriented),
             r.identifiability.rank, r.parameters.size());
  for (const studies::FittedParameter& p : r.parameters) {
    fmt::print(out, "  {:<28} {:>14.8g} -> {:>14.8g} +- {:.3g} {}{}\n", p.parameter.name, p.parameter.nominal, p.estimate,
               p.sigma, p.parameter.unit, p.identifiable ? "" : "  (not identifiable)");
  }
  for (const studies::ParameterCombination& c : r.identifiability.combinations) fmt::print(out, "  not identifiable: {}\n", c.text);
  std::size_t outliers = 0;
  for (const studies::MeasurementResidual& x : r.residuals) outliers += x.outlier ? 1 : 0;
  if (outliers > 0) fmt::print(out, "  {} outlier(s), listed in {}/summary.json\n", outliers, flags.out);
  studies::write_report_html(flags.out);
  fmt::print(out, "written to {}/ (calibrated_robot.json, summary.json, residuals.csv, report.md, report.html)\n", flags.out);
  return 0;
}

CLI::App* add_fit(CLI::App* calibrate, const std::shared_ptr<FitFlags>& flags) {
  CLI::App* fit = calibrate->add_subcommand(
      "fit", "identify robot parameters from measured poses (ceres::Problem, derivatives by the implicit function theorem)");
  flags->model.add_to(*fit);
  fit->add_option("--measurements", flags->measurements,
                  "CSV: x_des,y_des,z_des or L0_1..L0_m, and the measured x,y,z; optionally sigma (m); rigid platforms: "
                  "optionally roll,pitch,yaw (rad) and sigma_rot (rad)")->required();
  fit->add_option("--identify", flags->identify,
                  "parameters to identify, comma-separated registry names; [*] for every cable (pulleys[*].x, "
                  "cables[*].length_offset, cable.young_modulus[*], platform.mass, ...)")->required();
  fit->add_option("--out", flags->out, "output directory")->required();
  fit->add_option("--loss", flags->loss, "none, huber:DELTA or cauchy:DELTA (DELTA in standard deviations)")->capture_default_str();
  fit->add_option("--sigma", flags->sigma.position, "standard deviation of rows without a sigma column, m")
      ->check(CLI::PositiveNumber)->capture_default_str();
  fit->add_flag("--positions-only", flags->sigma.positions_only,
                "rigid platforms: fit the measured positions only, ignoring roll,pitch,yaw columns");
  fit->add_option("--sigma-rotation", flags->sigma.rotation,
                  "rigid platforms: standard deviation of each component of a measured orientation's error (rotation "
                  "vector) in rows without a sigma_rot column, rad")->check(CLI::PositiveNumber)->capture_default_str();
  return fit;
}

struct DesignFlags {
  ModelFlags model;  ///< --robot: the nominal robot
  std::vector<std::string> identify;
  int poses = 30;
  std::string candidates = "2000";
  std::string criterion = "D";
  studies::MeasurementNoise noise;
  bool positions_only = false;
  std::string box;
  std::string out;
  std::uint64_t seed = 1;
};

// --box, or RW_max of the nominal model.
core::AxisBox design_box(const DesignFlags& flags, const core::Robot& nominal, const core::EvaluationOptions& options,
                         std::string* source) {
  if (!flags.box.empty()) return studies::parse_box(flags.box);
  double spacing = 0.0;
  const core::AxisBox box = studies::rw_max_candidate_box(nominal, options, &spacing);
  *source = spacing > 0.0 ? fmt::format("RW_max of the nominal model at {:.4g} m spacing, less one spacing on every side", spacing)
                          : "RW_max of the nominal model (too thin to shrink by one spacing)";
  return box;
}

std::vector<core::Vec3> design_candidates(const DesignFlags& flags, const core::AxisBox& box) {
  const bool count = !flags.candidates.empty() && flags.candidates.find_first_not_of("0123456789") == std::string::npos;
  if (!count) return studies::read_desired_poses(flags.candidates);
  const unsigned long n = std::stoul(flags.candidates);
  if (n < 1 || n > 1000000) throw std::invalid_argument(fmt::format("--candidates {}: expected 1..1000000 or a poses file", n));
  return studies::sobol_poses(box, n);
}

int run_design(const DesignFlags& flags, std::ostream& out) {
  const core::EquilibriumModel model = flags.model.equilibrium_model();  // combinations refused before any work
  const core::Robot& nominal = model.robot();
  const core::EvaluationOptions& options = model.options();
  const studies::CalibrationParameters parameters(studies::split_identify_list(flags.identify), nominal, options);
  studies::MeasurementNoise noise = flags.noise;
  noise.orientation = !flags.positions_only;
  studies::DesignRequest request{flags.poses, studies::parse_design_criterion(flags.criterion), noise, flags.seed};
  request.box = design_box(flags, nominal, options, &request.box_source);
  request.candidates = design_candidates(flags, request.box);
  const studies::CampaignDesign d = studies::design_campaign(parameters, options, request);
  studies::write_design(flags.out, d, parameters, request);
  fmt::print(out, "candidates in ({:.4g}, {:.4g}, {:.4g}):({:.4g}, {:.4g}, {:.4g}) m, {}\n", request.box.min.x(), request.box.min.y(),
             request.box.min.z(), request.box.max.x(), request.box.max.y(), request.box.max.z(), request.box_source);
  const char* sense = studies::larger_is_better(request.criterion) ? "larger" : "smaller";
  fmt::print(out, "{} poses from {} feasible candidates (of {}), {}-criterion ({} is better): designed {:.6g}; 20 random designs "
                  "mean {:.6g}, best {:.6g}; regular grid of {} poses {:.6g}\n",
             flags.poses, d.feasible, d.offered, flags.criterion, sense, d.exchange.criterion, d.random_mean, d.random_best,
             d.grid_poses, d.grid);
  for (std::size_t j = 0; j < d.predicted_sigma.size(); ++j) {
    const studies::CalibrationParameter& p = parameters.parameters()[j];
    fmt::print(out, "  {:<28} predicted sigma {:.3g} {}\n", p.name, d.predicted_sigma[j], p.unit);
  }
  fmt::print(out, "written to {}/ (poses.csv, design.json)\n", flags.out);
  return 0;
}

CLI::App* add_design(CLI::App* calibrate, const std::shared_ptr<DesignFlags>& flags) {
  CLI::App* design = calibrate->add_subcommand(
      "design", "choose the poses to measure: a Fedorov exchange on the Fisher information of the identified parameters");
  flags->model.add_to(*design);
  design->add_option("--identify", flags->identify, "parameters to identify, as for calibrate fit")->required();
  design->add_option("--poses", flags->poses, "K, the number of poses to measure")->check(CLI::PositiveNumber)->capture_default_str();
  design->add_option("--candidates", flags->candidates,
                     "N Sobol' points in --box, or a CSV of x_des,y_des,z_des; the feasible ones are candidates")->capture_default_str();
  design->add_option("--criterion", flags->criterion, "D (log det), A (trace of the inverse) or E (smallest eigenvalue)")
      ->capture_default_str();
  design->add_option("--noise", flags->noise.position, "the tracker's standard deviation per coordinate, m")
      ->check(CLI::PositiveNumber)->capture_default_str();
  add_orientation_flags(design, &flags->noise, &flags->positions_only);
  design->add_option("--box", flags->box,
                     "candidates' and grid's box MIN:MAX, m (default: RW_max of the nominal model, on a grid of 1/50 of the "
                     "frame's largest extent, less one spacing on every side)");
  design->add_option("--seed", flags->seed, "seed of the starting and the random designs")->capture_default_str();
  design->add_option("--out", flags->out, "output directory")->required();
  return design;
}

}  // namespace

std::function<int(std::ostream& out)> add_calibrate_command(CLI::App& app) {
  CLI::App* calibrate = app.add_subcommand("calibrate", "measurement campaigns: fit robot parameters to measured poses, "
                                                        "design the poses to measure, simulate measurements of a true robot");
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
  simulate->add_option("--noise", flags->noise.position, "standard deviation of the measurement noise on each coordinate, m")
      ->check(CLI::NonNegativeNumber)->capture_default_str();
  add_orientation_flags(simulate, &flags->noise, &flags->positions_only);
  simulate->add_option("--seed", flags->seed, "seed of the noise")->capture_default_str();
  auto fit_flags = std::make_shared<FitFlags>();
  CLI::App* fit = add_fit(calibrate, fit_flags);
  auto design_flags = std::make_shared<DesignFlags>();
  CLI::App* design = add_design(calibrate, design_flags);
  return [flags, simulate, fit_flags, fit, design_flags, design](std::ostream& out) {
    if (*fit) return run_fit(*fit_flags, out);
    if (*design) return run_design(*design_flags, out);
    return *simulate ? run_simulate(*flags, out) : -1;
  };
}

}  // namespace cdpr::app
