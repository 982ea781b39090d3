#include "studies/calibration/measurement_simulation.hpp"

#include <fmt/format.h>

#include <cmath>
#include <stdexcept>

#include "core/robot/frame.hpp"
#include "core/robot/random_points.hpp"
#include "core/math/rotation.hpp"
#include "sensitivity/distribution.hpp"
#include "studies/compensation/command_execution.hpp"

namespace cdpr::studies {

namespace {

// A tension below the minimum (a slack cable, or one near its slack transition, whose
// parameters the pose barely shows; a pushing cable of the three-cable model) is not measured.
bool below_min_tension(const ExecutedCommand& r, double min_tension) {
  for (double t : r.tensions) {
    if (!std::isnan(t) && t < min_tension) return true;
  }
  return false;
}

void require_noise(double noise, const char* flag, const char* unit) {
  if (!(noise >= 0.0) || !std::isfinite(noise)) throw std::invalid_argument(fmt::format("{} = {} {} must be >= 0", flag, noise, unit));
}

// The tracker's reading of the truth's pose.
void measure(const ExecutedCommand& r, const MeasurementNoise& noise, std::uint64_t seed, std::size_t row, bool rigid,
             Measurement* m) {
  const sensitivity::Distribution normal = sensitivity::Distribution::normal(0.0, 1.0);
  const auto draw = [&](int k) { return normal.quantile(core::keyed_uniform(seed, row, static_cast<std::uint64_t>(k))); };
  for (int k = 0; k < 3; ++k) m->measured[k] = r.p[k] + noise.position * draw(k);
  m->sigma = noise.position;
  if (!rigid || !noise.orientation) return;
  m->has_orientation = true;
  m->rpy = core::rpy_from_rotation(r.R * core::rotation_exp(core::Vec3(noise.rotation * core::Vec3(draw(3), draw(4), draw(5)))));
  m->sigma_rotation = noise.rotation;
}

}  // namespace

SimulatedCampaign simulate_measurements(const core::Robot& truth, const core::Robot& nominal,
                                        const std::vector<core::Vec3>& poses, const core::EvaluationOptions& options,
                                        const MeasurementNoise& noise, std::uint64_t seed) {
  require_noise(noise.position, "--noise", "m");
  require_noise(noise.rotation, "--noise-rotation", "rad");
  if (truth.cable_count() != nominal.cable_count()) {
    throw std::invalid_argument(fmt::format("the true robot has {} cables, the nominal {}", truth.cable_count(), nominal.cable_count()));
  }
  const core::Frame frame(truth);
  for (std::size_t i = 0; i < poses.size(); ++i) {
    try {
      frame.require(poses[i]);
    } catch (const std::invalid_argument& e) {
      throw std::invalid_argument(fmt::format("pose {}: {}", i + 1, e.what()));
    }
  }
  SimulatedCampaign out;
  for (std::size_t i = 0; i < poses.size(); ++i) {
    Measurement m{i + 1, poses[i], true, standard_lengths(nominal, poses[i], options)};
    // The truth's equilibrium with the commanded lengths (the three-cable model's feasible set
    // of smallest error), whatever the model's kind.
    ExecutedCommand r = execute_command(truth, poses[i], LengthCommand{m.commanded, false, {}, {}}, options);
    if (r.status == core::SetStatus::kConverged && below_min_tension(r, options.model.min_tension)) r.status = core::SetStatus::kSlack;
    if (r.status != core::SetStatus::kConverged) {
      out.skipped.emplace_back(i + 1, r.status);
      continue;
    }
    measure(r, noise, seed, i, truth.rigid_platform(), &m);
    out.measurements.push_back(std::move(m));
  }
  return out;
}

}  // namespace cdpr::studies
