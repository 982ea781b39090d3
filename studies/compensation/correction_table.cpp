#include "studies/compensation/correction_table.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "engine/chunked_evaluation.hpp"
#include "engine/memory_budget.hpp"
#include "studies/compensation/command_execution.hpp"

namespace cdpr::studies {

namespace {

// g's nodes with cells(a) cells along each axis a, spanning the box.
template <typename Cells>
core::GridSpec with_cells(const core::AxisBox& box, core::GridSpec g, Cells cells) {
  for (int a = 0; a < 3; ++a) {
    const auto k = static_cast<std::size_t>(a);
    g.n[k] = cells(g.n[k] - 1) + 1;
    g.spacing[a] = (box.max[a] - box.min[a]) / (g.n[k] - 1);
  }
  return g;
}

}  // namespace

core::GridSpec make_table_grid(const core::Robot& robot, const core::AxisBox& box, double spacing, int cells_multiple,
                               const std::string& spacing_flag) {
  const core::Vec3& min = box.min;
  const core::Vec3& max = box.max;
  if (!min.allFinite() || !max.allFinite() || !((max - min).minCoeff() > 0.0)) {
    throw std::invalid_argument(fmt::format("--box ({}, {}, {}):({}, {}, {}) m: every coordinate finite and MIN < MAX "
                                            "on each axis", min.x(), min.y(), min.z(), max.x(), max.y(), max.z()));
  }
  for (int corner = 0; corner < 8; ++corner) {
    const core::Vec3 c((corner & 1) ? max.x() : min.x(), (corner & 2) ? max.y() : min.y(), (corner & 4) ? max.z() : min.z());
    try {
      core::require_inside_frame(robot, c);
    } catch (const std::invalid_argument& e) {
      throw std::invalid_argument(fmt::format("--box: corner ({}, {}, {}) m is outside the frame ({})", c.x(), c.y(), c.z(), e.what()));
    }
  }
  const double side = (max - min).minCoeff();
  if (!(spacing > 0.0) || !(spacing <= side)) {
    throw std::invalid_argument(fmt::format("{} {} m: the spacing must be > 0 and at most the box's smallest side, {} m",
                                            spacing_flag, spacing, side));
  }
  constexpr double kMaxCellsPerAxis = 1e6;
  if ((max - min).maxCoeff() / spacing > kMaxCellsPerAxis) {
    throw std::invalid_argument(fmt::format("{} {} m: more than {:g} cells along the box's longest side, {} m", spacing_flag,
                                            spacing, kMaxCellsPerAxis, (max - min).maxCoeff()));
  }
  // The grid of cells_multiple times the spacing, each of its cells then cut in cells_multiple.
  return with_cells(box, core::grid_over_box(min, max, spacing * cells_multiple),
                    [cells_multiple](int cells) { return cells * cells_multiple; });
}

core::GridSpec coarser_grid(const core::AxisBox& box, const core::GridSpec& g, int factor) {
  return with_cells(box, g, [factor](int cells) { return cells / factor; });
}

namespace {

TableRecord empty_record() {
  TableRecord r{};
  std::fill(std::begin(r.correction), std::end(r.correction), std::numeric_limits<double>::quiet_NaN());
  std::fill(std::begin(r.tension), std::end(r.tension), std::numeric_limits<double>::quiet_NaN());
  return r;
}

}  // namespace

TableRecord table_record(const core::Robot& robot, const core::Vec3& p_des, const core::EvaluationOptions& options) {
  TableRecord r = empty_record();
  LengthCommand c;
  if (!compensated_command(robot, p_des, options, &c)) return r;
  const std::vector<double> standard = standard_lengths(robot, p_des, options);
  for (std::size_t i = 0; i < c.lengths.size(); ++i) {
    r.correction[i] = c.lengths[i] - standard[i];  // NaN outside a three-cable set
    r.tension[i] = c.tensions[i];
  }
  if (c.three_cables) r.set_code = 100 * (c.set[0] + 1) + 10 * (c.set[1] + 1) + (c.set[2] + 1);
  r.commanded = 1;
  return r;
}

CorrectionTable build_correction_table(const core::Robot& robot, const core::AxisBox& box, const core::GridSpec& grid,
                                       const core::EvaluationOptions& options, const engine::EngineOptions& engine,
                                       double memory_budget) {
  if (robot.cable_count() > kMaxTableCables) {
    throw std::invalid_argument(fmt::format("a correction table holds at most {} cables; the robot has {}", kMaxTableCables,
                                            robot.cable_count()));
  }
  engine::require_memory("the correction table", static_cast<double>(grid.n[0]) * grid.n[1] * grid.n[2],
                         sizeof(TableRecord), memory_budget);
  CorrectionTable table;
  table.box = box;
  table.grid = grid;
  table.cables = robot.cable_count();
  table.records = engine::evaluate_chunks<TableRecord>(grid.size(), 0, engine, [&](std::size_t begin, std::size_t end, TableRecord* out) {
    for (std::size_t i = begin; i < end; ++i) out[i - begin] = table_record(robot, grid.node(i), options);
  });
  return table;
}

bool interpolate_corrections(const CorrectionTable& table, const core::Vec3& p, TableRecord* out) {
  const core::GridSpec& g = table.grid;
  std::array<std::size_t, 3> cell{};
  core::Vec3 f;
  for (int a = 0; a < 3; ++a) {
    const double u = (p[a] - g.origin[a]) / g.spacing[a];
    if (!(u >= -1e-9 && u <= g.n[static_cast<std::size_t>(a)] - 1 + 1e-9)) return false;
    const double i = std::clamp(std::floor(u), 0.0, static_cast<double>(g.n[static_cast<std::size_t>(a)] - 2));
    cell[static_cast<std::size_t>(a)] = static_cast<std::size_t>(i);
    f[a] = u - i;
  }
  *out = empty_record();
  std::fill(std::begin(out->correction), std::begin(out->correction) + table.cables, 0.0);
  for (int corner = 0; corner < 8; ++corner) {
    const auto step = [&](std::size_t a, int bit) { return static_cast<int>(cell[a]) + ((corner >> bit) & 1); };
    const TableRecord& r = table.records[g.index(step(0, 0), step(1, 1), step(2, 2))];
    if (!r.commanded || (corner > 0 && r.set_code != out->set_code)) return false;
    out->set_code = r.set_code;
    const double w = ((corner & 1) ? f[0] : 1 - f[0]) * ((corner & 2) ? f[1] : 1 - f[1]) * ((corner & 4) ? f[2] : 1 - f[2]);
    for (int i = 0; i < table.cables; ++i) out->correction[i] += w * r.correction[i];
  }
  out->commanded = 1;
  return true;
}

}  // namespace cdpr::studies
