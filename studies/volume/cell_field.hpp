#pragma once
// The error at every cell of a volume grid: solved at a cell's centre, or filled in from the
// solved corners of a block whose corners agree (the adaptive rule).

#include <cstdint>
#include <string>
#include <vector>

#include "core/workspace/workspace.hpp"
#include "studies/evaluation/error_measure.hpp"
#include "studies/evaluation/status_counts.hpp"
#include "studies/study_context.hpp"

namespace cdpr::studies {

struct CellValue {
  double error = 0.0;              ///< m: solved, or interpolated from the block's corners
  double orientation_error = 0.0;  ///< rad
  PointStatus status = PointStatus::kOutsideFrame;
  bool pushing = false;
  bool solved = false;

  bool feasible() const { return status == PointStatus::kConverged; }
  double measured(ErrorMeasure measure) const {
    return measure == ErrorMeasure::kOrientation ? orientation_error : error;
  }
};

struct CellField {
  core::GridSpec grid;
  std::vector<CellValue> values;     ///< grid order, one per cell
  std::vector<PointRecord> records;  ///< the solved cells only, in grid order

  std::size_t solved() const { return records.size(); }
};

/// Every cell's centre solved (checkpointed as `name`).
CellField counted_field(const StudyContext& ctx, const std::string& name, const core::GridSpec& grid);

/// The value of a solved record.
CellValue solved_value(const PointRecord& r);

/// Cells by status (pushing sets counted among the feasible ones, as count_statuses does).
StatusCounts count_cells(const std::vector<CellValue>& values);

/// Volume of the cells that are feasible with an error <= limit.
double limited_volume(const CellField& field, double cell_volume, double limit,
                      ErrorMeasure measure = ErrorMeasure::kPosition);

}  // namespace cdpr::studies
