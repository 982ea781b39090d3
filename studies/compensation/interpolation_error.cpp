#include "studies/compensation/interpolation_error.hpp"

#include <algorithm>
#include <array>
#include <cmath>

#include "studies/compensation/command_execution.hpp"

namespace cdpr::studies {

namespace {

core::CableSet set_of(std::int32_t code) { return {code / 100 - 1, (code / 10) % 10 - 1, code % 10 - 1}; }

// The centres of about `samples` cells spread evenly over the grid: every s-th cell along
// each axis from the middle of the first s, s^3 ~ cells / samples.
std::vector<core::Vec3> sample_centres(const core::GridSpec& g, int samples) {
  const std::array<int, 3> cells{g.n[0] - 1, g.n[1] - 1, g.n[2] - 1};
  const double total = static_cast<double>(cells[0]) * cells[1] * cells[2];
  const int s = std::max(1, static_cast<int>(std::lround(std::cbrt(total / std::max(1, samples)))));
  std::vector<core::Vec3> centres;
  for (int k = s / 2; k < cells[2]; k += s) {
    for (int j = s / 2; j < cells[1]; j += s) {
      for (int i = s / 2; i < cells[0]; i += s) {
        centres.push_back(g.origin + core::Vec3(i + 0.5, j + 0.5, k + 0.5).cwiseProduct(g.spacing));
      }
    }
  }
  return centres;
}

}  // namespace

double reached_error(const core::Robot& robot, const core::Vec3& p_des, const TableRecord& corrections,
                     const core::EvaluationOptions& options, bool* feasible) {
  LengthCommand command{standard_lengths(robot, p_des, options), corrections.set_code != 0,
                        corrections.set_code != 0 ? set_of(corrections.set_code) : core::CableSet{}, {}};
  for (std::size_t i = 0; i < command.lengths.size(); ++i) command.lengths[i] += corrections.correction[i];
  const ExecutedCommand r = execute_command(robot, p_des, command, options);
  *feasible = r.feasible();
  return r.error;
}

namespace {

void add_point(const core::Robot& robot, const core::Vec3& p, const TableRecord& exact, const TableRecord& interpolated,
               const core::EvaluationOptions& options, InterpolationError* e, double* squares) {
  for (int i = 0; i < robot.cable_count(); ++i) {
    if (std::isnan(exact.correction[i])) continue;
    e->max_length_error = std::max(e->max_length_error, std::abs(interpolated.correction[i] - exact.correction[i]));
  }
  bool feasible = false;
  const double error = reached_error(robot, p, interpolated, options, &feasible);
  ++e->points;
  if (!feasible) {
    ++e->failed;
    return;
  }
  e->max_pose_error = std::max(e->max_pose_error, error);
  *squares += error * error;
}

}  // namespace

InterpolationError measure_interpolation_error(const core::Robot& robot, const CorrectionTable& table,
                                               const core::EvaluationOptions& options, int samples) {
  InterpolationError e;
  e.spacing = table.grid.spacing;
  double squares = 0.0;
  for (const core::Vec3& p : sample_centres(table.grid, samples)) {
    TableRecord interpolated;
    if (!interpolate_corrections(table, p, &interpolated)) continue;
    const TableRecord exact = table_record(robot, p, options);
    if (!exact.commanded || exact.set_code != interpolated.set_code) continue;
    add_point(robot, p, exact, interpolated, options, &e, &squares);
  }
  const int solved = e.points - e.failed;
  e.rms_pose_error = solved > 0 ? std::sqrt(squares / solved) : 0.0;
  return e;
}

CompensatedErrors table_errors(const core::Robot& robot, const CorrectionTable& table,
                                const std::vector<core::Vec3>& poses, const core::EvaluationOptions& options) {
  CompensatedErrors out;
  out.pairs = poses.size();
  double sum = 0.0;
  for (const core::Vec3& p : poses) {
    TableRecord interpolated;
    bool feasible = false;
    const double error = interpolate_corrections(table, p, &interpolated) ? reached_error(robot, p, interpolated, options, &feasible) : 0.0;
    if (!feasible) {
      ++out.failures;
      continue;
    }
    sum += error;
    out.max_error = std::max(out.max_error, error);
  }
  const std::size_t solved = out.pairs - out.failures;
  out.mean_error = solved ? sum / static_cast<double>(solved) : std::nan("");
  out.mean_orientation_error = std::nan("");
  return out;
}

}  // namespace cdpr::studies
