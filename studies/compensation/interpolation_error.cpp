#include "studies/compensation/interpolation_error.hpp"

#include <algorithm>
#include <cmath>

#include "core/cable_geometry.hpp"
#include "core/degm_problem.hpp"
#include "core/redundant_compensation.hpp"

namespace cdpr::studies {

namespace {

core::CableSet set_of(std::int32_t code) { return {code / 100 - 1, (code / 10) % 10 - 1, code % 10 - 1}; }

std::vector<double> standard_lengths(const core::Robot& robot, const core::Vec3& p, const core::Mat3& R) {
  std::vector<double> lengths;
  for (int i = 0; i < robot.cable_count(); ++i) {
    const auto k = static_cast<std::size_t>(i);
    lengths.push_back(core::standard_length<double>(robot.pulleys[k], robot.winches[k], core::Vec3(p + R * robot.anchor(i))));
  }
  return lengths;
}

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
  const core::Mat3 R = robot.rigid_platform() ? core::rotation_from_rpy(options.model.orientation) : core::Mat3::Identity();
  std::vector<double> lengths = standard_lengths(robot, p_des, R);
  if (corrections.set_code == 0) {
    for (std::size_t i = 0; i < lengths.size(); ++i) lengths[i] += corrections.correction[i];
    const core::CommandedLengths commanded{lengths, core::Vec3::Zero()};
    const core::RigidResult r = core::solve_every_cable(robot, p_des, R, options, &commanded);
    *feasible = r.feasible();
    return r.error;
  }
  const core::CableSet set = set_of(corrections.set_code);
  core::Vec3 L0;
  for (int k = 0; k < 3; ++k) L0[k] = lengths[static_cast<std::size_t>(set[k])] + corrections.correction[set[k]];
  const core::DegmProblem problem = core::make_degm_problem_with_lengths(robot, set, L0, options.model);
  const core::SetResult r = core::evaluate_problem(robot, problem, p_des, p_des, options);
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

}  // namespace cdpr::studies
