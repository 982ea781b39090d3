#include "studies/volume/cell_field.hpp"

namespace cdpr::studies {

CellValue solved_value(const PointRecord& r) {
  CellValue v;
  v.error = r.error;
  v.orientation_error = r.orientation_error;
  v.status = r.status;
  v.pushing = r.feasible() && r.pushing();
  v.solved = true;
  return v;
}

CellField counted_field(const StudyContext& ctx, const std::string& name, const core::GridSpec& grid) {
  CellField field;
  field.grid = grid;
  field.records = ctx.evaluate(name, grid.nodes());
  field.values.reserve(field.records.size());
  for (const PointRecord& r : field.records) field.values.push_back(solved_value(r));
  return field;
}

StatusCounts count_cells(const std::vector<CellValue>& values) {
  StatusCounts counts;
  for (const CellValue& v : values) counts.add(v.status, v.pushing);
  return counts;
}

double limited_volume(const CellField& field, double cell_volume, double limit, ErrorMeasure measure) {
  std::size_t count = 0;
  for (const CellValue& v : field.values) count += v.feasible() && v.measured(measure) <= limit;
  return static_cast<double>(count) * cell_volume;
}

}  // namespace cdpr::studies
