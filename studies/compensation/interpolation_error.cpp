#include "studies/compensation/interpolation_error.hpp"

#include <algorithm>
#include <cmath>

#include "studies/compensation/command_execution.hpp"

namespace cdpr::studies {

namespace {

core::CableSet set_of(std::int32_t code) { return {code / 100 - 1, (code / 10) % 10 - 1, code % 10 - 1}; }

// The centre of cell `c` (x fastest) of the grid.
core::Vec3 cell_centre(const TableGrid& g, std::size_t c) {
  const auto cx = static_cast<std::size_t>(g.nodes[0] - 1), cy = static_cast<std::size_t>(g.nodes[1] - 1);
  const core::Vec3 steps(static_cast<double>(c % cx) + 0.5, static_cast<double>((c / cx) % cy) + 0.5,
                         static_cast<double>(c / (cx * cy)) + 0.5);
  return g.min + steps.cwiseProduct(g.spacing);
}

}  // namespace

double reached_error(const core::Robot& robot, const core::Vec3& p_des, const TableRecord& corrections,
                     const core::EvaluationOptions& options, bool* feasible) {
  LengthCommand command{standard_lengths(robot, p_des, options), corrections.set_code != 0,
                        corrections.set_code != 0 ? set_of(corrections.set_code) : core::CableSet{}};
  for (std::size_t i = 0; i < command.lengths.size(); ++i) command.lengths[i] += corrections.correction[i];
  const ExecutedCommand r = execute_command(robot, p_des, command, options);
  *feasible = r.feasible;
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
  const TableGrid& g = table.grid;
  const std::size_t cells = static_cast<std::size_t>(g.nodes[0] - 1) * static_cast<std::size_t>(g.nodes[1] - 1) *
                            static_cast<std::size_t>(g.nodes[2] - 1);
  const std::size_t stride = std::max<std::size_t>(1, cells / static_cast<std::size_t>(std::max(1, samples)));
  InterpolationError e;
  e.spacing = g.spacing;
  double squares = 0.0;
  for (std::size_t c = stride / 2; c < cells; c += stride) {
    const core::Vec3 p = cell_centre(g, c);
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
