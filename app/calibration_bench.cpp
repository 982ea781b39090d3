#include "app/calibration_bench.hpp"

#include <fmt/format.h>
#include <fmt/ostream.h>

#include <chrono>
#include <memory>

#include "app/model_flags.hpp"
#include "studies/calibration/calibration_fit.hpp"
#include "studies/calibration/design_study.hpp"
#include "studies/calibration/measurement_simulation.hpp"
#include "studies/calibration/robot_perturbation.hpp"

namespace cdpr::app {

namespace {

struct CalibrationBenchFlags {
  ModelFlags model;
  int measurements = 100;
  int candidates = 10000;
  int poses = 30;
  std::uint64_t seed = 1;
};

const std::vector<std::string> kBenchIdentify = {"pulleys[*].x", "pulleys[*].y", "pulleys[*].z", "cables[*].length_offset",
                                                 "cable.young_modulus[*]"};

template <typename Body>
double seconds_of(Body body) {
  const auto start = std::chrono::steady_clock::now();
  body();
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

int run_calibration_bench(const CalibrationBenchFlags& flags, std::ostream& out) {
  const core::Robot nominal = flags.model.robot_model();
  const core::EvaluationOptions options = flags.model.evaluation_options();
  const studies::CalibrationParameters parameters(kBenchIdentify, nominal, options);
  const core::AxisBox box{core::Vec3(-1.5, -1.5, 0.5), core::Vec3(1.5, 1.5, 3.0)};
  const core::Robot truth = studies::perturbed_robot(nominal, {0.005, 0.010, 0.20}, flags.seed);
  const std::vector<core::Vec3> poses = studies::sobol_poses(box, static_cast<std::size_t>(flags.measurements) + 1);
  const std::vector<core::Vec3> used(poses.begin() + 1, poses.end());  // the first Sobol' point is the box's corner
  const studies::SimulatedCampaign m = studies::simulate_measurements(truth, nominal, used, options, studies::MeasurementNoise{}, flags.seed);
  studies::CalibrationResult fit;
  const double fit_seconds = seconds_of([&] { fit = studies::calibrate(nominal, options, m.measurements, parameters, {}); });
  const studies::DesignRequest request{flags.poses, studies::DesignCriterion::kD, studies::MeasurementNoise{}, flags.seed,
                                       studies::sobol_poses(box, static_cast<std::size_t>(flags.candidates)), box};
  studies::CampaignDesign design;
  const double design_seconds = seconds_of([&] { design = studies::design_campaign(parameters, options, request); });
  fmt::print(out, "calibration on {} ({} parameters, one core)\n", nominal.name, parameters.size());
  fmt::print(out, "  fit of {} measurements: {:.3f} s ({} iterations, residual RMS {:.4f} mm; target < 1 s: {:.2f} of it)\n",
             m.measurements.size(), fit_seconds, fit.iterations, 1e3 * fit.rms_after, fit_seconds / 1.0);
  fmt::print(out, "  design of {} poses from {} candidates ({} feasible): {:.3f} s ({} sweeps; target < 10 s: {:.2f} of it)\n",
             flags.poses, flags.candidates, design.feasible, design_seconds, design.exchange.sweeps, design_seconds / 10.0);
  return 0;
}

}  // namespace

std::function<int(std::ostream& out)> add_calibration_bench(CLI::App& bench) {
  auto flags = std::make_shared<CalibrationBenchFlags>();
  CLI::App* cmd = bench.add_subcommand("calibration", "time of a calibration fit (20 parameters) and of a designed campaign");
  flags->model.add_to(*cmd);
  cmd->add_option("--measurements", flags->measurements, "measurements of the fit")->check(CLI::Range(20, 100000))->capture_default_str();
  cmd->add_option("--candidates", flags->candidates, "candidates of the design")->check(CLI::Range(30, 1000000))->capture_default_str();
  cmd->add_option("--poses", flags->poses, "K of the design")->check(CLI::Range(7, 10000))->capture_default_str();
  cmd->add_option("--seed", flags->seed, "seed of the perturbed truth and the noise")->capture_default_str();
  return [flags, cmd](std::ostream& out) { return *cmd ? run_calibration_bench(*flags, out) : -1; };
}

}  // namespace cdpr::app
