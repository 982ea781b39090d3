#pragma once
// The correction table at the edges: DIR/corrections.csv (one row per node), DIR/table.json
// (the grid, the model and the measured interpolation error) and DIR/corrections.h (a C
// header with the table as a static array, for a controller).

#include <string>
#include <vector>

#include "studies/compensation/interpolation_error.hpp"

namespace cdpr::studies {

/// The interpolation error at the table's spacing and at coarser ones, its measured order
/// (log of the rms pose errors' ratio over log of the spacings' ratio, between successive
/// spacings) and
/// the spacing at which the largest pose error would be 0.1 mm at order 2.
struct InterpolationStudy {
  std::vector<InterpolationError> errors;  ///< finest first
  std::vector<double> orders;              ///< one per pair of successive spacings (rms pose error)
  double spacing_for_target = 0.0;         ///< m, from the finest spacing's error
  double target = 1e-4;                    ///< m
};

/// The errors of `errors` (finest first) and what they imply.
InterpolationStudy interpolation_study(std::vector<InterpolationError> errors, double target);

void write_correction_table(const std::string& dir, const core::Robot& robot, const core::EvaluationOptions& options,
                            const CorrectionTable& table, const InterpolationStudy& study);

}  // namespace cdpr::studies
