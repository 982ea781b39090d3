#include "studies/compensation/correction_table.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "core/compensation.hpp"
#include "core/redundant_compensation.hpp"
#include "engine/chunked_evaluation.hpp"
#include "engine/memory_budget.hpp"
#include "studies/compensation/command_execution.hpp"

namespace cdpr::studies {

std::size_t TableGrid::size() const {
  return static_cast<std::size_t>(nodes[0]) * static_cast<std::size_t>(nodes[1]) * static_cast<std::size_t>(nodes[2]);
}

core::Vec3 TableGrid::node(std::size_t index) const {
  const auto nx = static_cast<std::size_t>(nodes[0]), ny = static_cast<std::size_t>(nodes[1]);
  const core::Vec3 steps(static_cast<double>(index % nx), static_cast<double>((index / nx) % ny),
                         static_cast<double>(index / (nx * ny)));
  return min + steps.cwiseProduct(spacing);
}

TableGrid make_table_grid(const core::Robot& robot, const core::Vec3& min, const core::Vec3& max, double spacing,
                          int cells_multiple, const std::string& spacing_flag) {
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
  TableGrid grid;
  grid.min = min;
  grid.max = max;
  for (int a = 0; a < 3; ++a) {
    const double extent = max[a] - min[a];
    const int cells = static_cast<int>(std::ceil(extent / (spacing * cells_multiple) - 1e-9)) * cells_multiple;
    grid.nodes[static_cast<std::size_t>(a)] = cells + 1;
    grid.spacing[a] = extent / (grid.nodes[static_cast<std::size_t>(a)] - 1);
  }
  return grid;
}

TableGrid coarser_grid(const TableGrid& g, int factor) {
  TableGrid coarse = g;
  for (std::size_t a = 0; a < 3; ++a) {
    coarse.nodes[a] = (g.nodes[a] - 1) / factor + 1;
    coarse.spacing[static_cast<Eigen::Index>(a)] = (g.max[static_cast<Eigen::Index>(a)] - g.min[static_cast<Eigen::Index>(a)]) / (coarse.nodes[a] - 1);
  }
  return coarse;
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
  if (commands_every_cable(robot, options)) {
    const core::RedundantCommand c =
        core::compensate_redundant(robot, p_des, core::rotation_from_rpy(options.model.orientation), options.model);
    if (!c.holds()) return r;
    for (std::size_t i = 0; i < c.compensated.size(); ++i) {
      r.correction[i] = c.compensated[i] - c.standard[i];
      r.tension[i] = c.distribution.tensions[static_cast<Eigen::Index>(i)];
    }
    r.commanded = 1;
    return r;
  }
  const core::CompensationResult c = core::compensate_point(robot, p_des, options);
  if (!c.feasible()) return r;
  const core::CompensatedSet& s = c.commands[static_cast<std::size_t>(c.chosen)];
  for (int k = 0; k < 3; ++k) {
    r.correction[s.set[k]] = s.compensated[k] - s.standard[k];
    r.tension[s.set[k]] = s.tensions[k];
  }
  r.set_code = 100 * (s.set[0] + 1) + 10 * (s.set[1] + 1) + (s.set[2] + 1);
  r.commanded = 1;
  return r;
}

CorrectionTable build_correction_table(const core::Robot& robot, const TableGrid& grid,
                                       const core::EvaluationOptions& options, const engine::EngineOptions& engine,
                                       double memory_budget) {
  if (robot.cable_count() > kMaxTableCables) {
    throw std::invalid_argument(fmt::format("a correction table holds at most {} cables; the robot has {}", kMaxTableCables,
                                            robot.cable_count()));
  }
  engine::require_memory("the correction table", static_cast<double>(grid.nodes[0]) * grid.nodes[1] * grid.nodes[2],
                         sizeof(TableRecord), memory_budget);
  CorrectionTable table;
  table.grid = grid;
  table.cables = robot.cable_count();
  table.records = engine::evaluate_chunks<TableRecord>(grid.size(), 0, engine, [&](std::size_t begin, std::size_t end, TableRecord* out) {
    for (std::size_t i = begin; i < end; ++i) out[i - begin] = table_record(robot, grid.node(i), options);
  });
  return table;
}

bool interpolate_corrections(const CorrectionTable& table, const core::Vec3& p, TableRecord* out) {
  const TableGrid& g = table.grid;
  std::array<std::size_t, 3> cell{};
  core::Vec3 f;
  for (int a = 0; a < 3; ++a) {
    const double u = (p[a] - g.min[a]) / g.spacing[a];
    if (!(u >= -1e-9 && u <= g.nodes[static_cast<std::size_t>(a)] - 1 + 1e-9)) return false;
    const double i = std::clamp(std::floor(u), 0.0, static_cast<double>(g.nodes[static_cast<std::size_t>(a)] - 2));
    cell[static_cast<std::size_t>(a)] = static_cast<std::size_t>(i);
    f[a] = u - i;
  }
  *out = empty_record();
  std::fill(std::begin(out->correction), std::begin(out->correction) + table.cables, 0.0);
  const auto nx = static_cast<std::size_t>(g.nodes[0]), ny = static_cast<std::size_t>(g.nodes[1]);
  for (int corner = 0; corner < 8; ++corner) {
    const std::size_t ix = cell[0] + (corner & 1), iy = cell[1] + ((corner >> 1) & 1), iz = cell[2] + ((corner >> 2) & 1);
    const TableRecord& r = table.records[ix + nx * (iy + ny * iz)];
    if (!r.commanded || (corner > 0 && r.set_code != out->set_code)) return false;
    out->set_code = r.set_code;
    const double w = ((corner & 1) ? f[0] : 1 - f[0]) * ((corner & 2) ? f[1] : 1 - f[1]) * ((corner & 4) ? f[2] : 1 - f[2]);
    for (int i = 0; i < table.cables; ++i) out->correction[i] += w * r.correction[i];
  }
  out->commanded = 1;
  return true;
}

}  // namespace cdpr::studies
