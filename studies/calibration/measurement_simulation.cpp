#include "studies/calibration/measurement_simulation.hpp"

#include <fmt/format.h>
#include <fmt/os.h>

#include <cmath>
#include <stdexcept>

#include "core/frame.hpp"
#include "core/random_points.hpp"
#include "sensitivity/distribution.hpp"
#include "studies/compensation/command_execution.hpp"
#include "studies/numeric_csv.hpp"

namespace cdpr::studies {

namespace {

// The truth's equilibrium with the commanded lengths: the best-three model's feasible set of
// smallest error (its last candidate's status when none is feasible), or every cable.
ExecutedCommand truth_pose(const core::Robot& truth, const core::Vec3& p_des, const std::vector<double>& commanded,
                           const core::EvaluationOptions& options) {
  if (core::every_cable_equilibrium(truth, options.model)) {
    return execute_command(truth, p_des, LengthCommand{commanded, false, {}, {}}, options);
  }
  const core::PointResult r = core::evaluate_point_with_lengths(truth, p_des, commanded, options);
  if (r.feasible()) return {r.chosen().status, r.chosen().p};
  return {r.candidates.empty() ? core::SetStatus::kInaccessible : r.candidates.back().status};
}

}  // namespace

SimulatedCampaign simulate_measurements(const core::Robot& truth, const core::Robot& nominal,
                                        const std::vector<core::Vec3>& poses, const core::EvaluationOptions& options,
                                        double noise, std::uint64_t seed) {
  if (!(noise >= 0.0) || !std::isfinite(noise)) throw std::invalid_argument(fmt::format("--noise = {} m must be >= 0", noise));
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
  const sensitivity::Distribution normal = sensitivity::Distribution::normal(0.0, 1.0);
  for (std::size_t i = 0; i < poses.size(); ++i) {
    Measurement m{i + 1, poses[i], standard_lengths(nominal, poses[i], options), core::Vec3::Zero(), core::Vec3::Zero(), noise};
    const ExecutedCommand r = truth_pose(truth, poses[i], m.commanded, options);
    if (r.status != core::SetStatus::kConverged) {
      out.skipped.emplace_back(i + 1, r.status);
      continue;
    }
    for (int k = 0; k < 3; ++k) m.measured[k] = r.p[k] + noise * normal.quantile(core::keyed_uniform(seed, i, static_cast<std::uint64_t>(k)));
    m.rpy = core::rpy_from_rotation(r.R);
    out.measurements.push_back(std::move(m));
  }
  return out;
}

std::vector<core::Vec3> read_desired_poses(const std::string& path) {
  const NumericTable t = read_numeric_csv(path);
  const std::size_t x = t.require("x_des"), y = t.require("y_des"), z = t.require("z_des");
  std::vector<core::Vec3> poses;
  for (const std::vector<double>& row : t.rows) poses.emplace_back(row[x], row[y], row[z]);
  return poses;
}

void write_measurements_csv(const std::string& path, const SimulatedCampaign& campaign, int cables, bool rigid) {
  auto out = fmt::output_file(path);
  out.print("x_des,y_des,z_des");
  for (int i = 1; i <= cables; ++i) out.print(",L0_{}", i);
  out.print(",x,y,z{},sigma\n", rigid ? ",roll,pitch,yaw" : "");
  for (const Measurement& r : campaign.measurements) {
    out.print("{:.17g},{:.17g},{:.17g}", r.p_des.x(), r.p_des.y(), r.p_des.z());
    for (double L : r.commanded) out.print(",{:.17g}", L);
    out.print(",{:.17g},{:.17g},{:.17g}", r.measured.x(), r.measured.y(), r.measured.z());
    if (rigid) out.print(",{:.17g},{:.17g},{:.17g}", r.rpy.x(), r.rpy.y(), r.rpy.z());
    out.print(",{:.17g}\n", r.sigma);
  }
}

}  // namespace cdpr::studies
