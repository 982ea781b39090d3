#pragma once
// The error a controller makes by interpolating a correction table (trilinear) instead of
// computing the compensated command: measured between the nodes, in the lengths and in the
// pose the model reaches with the interpolated command.

#include "studies/compensation/compensated_errors.hpp"
#include "studies/compensation/correction_table.hpp"

namespace cdpr::studies {

struct InterpolationError {
  core::Vec3 spacing = core::Vec3::Zero();  ///< the table's, m
  int points = 0;                  ///< cell centres compared
  double max_length_error = 0.0;   ///< largest |dL interpolated - dL exact| over cables and points, m
  double max_pose_error = 0.0;     ///< largest distance from p_des of the pose the interpolated command reaches, m
  double rms_pose_error = 0.0;     ///< m
  int failed = 0;                  ///< centres where the interpolated command's equilibrium is not feasible
};

/// At the centres of about `samples` cells, evenly spread (every s-th cell along each axis),
/// where the eight corners and the
/// exact command share one set (a set change between corners is not interpolated by a
/// controller that switches sets): the exact command there against the interpolated one.
/// Every table measured at its own cell centres, the point of largest error in a cell for a
/// quadratic field, so that errors at several spacings compare.
InterpolationError measure_interpolation_error(const core::Robot& robot, const CorrectionTable& table,
                                               const core::EvaluationOptions& options, int samples);

/// The error of a controller interpolating `table` at each pose, executed by `robot` (the
/// table's own robot: the interpolation's error alone). Poses the table cannot interpolate
/// (outside it, or a cell whose corners switch sets) are failures, never averaged.
CompensatedErrors table_errors(const core::Robot& robot, const CorrectionTable& table,
                                      const std::vector<core::Vec3>& poses, const core::EvaluationOptions& options);

/// The pose the model reaches at p_des with the standard lengths plus `corrections`
/// (the every-cable model or the three-cable set of record.set_code), its distance from p_des
/// and whether the equilibrium is feasible.
double reached_error(const core::Robot& robot, const core::Vec3& p_des, const TableRecord& corrections,
                     const core::EvaluationOptions& options, bool* feasible);

}  // namespace cdpr::studies
