#pragma once
// A correction table a controller interpolates (docs/compensation.md): the compensated
// command's correction dL_i = L0_i - L_TS,i at the nodes of a regular grid over a box, and
// the error trilinear interpolation of it leaves at points between the nodes.

#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "core/three_cable/point_evaluation.hpp"
#include "core/workspace/workspace.hpp"
#include "engine/engine_options.hpp"

namespace cdpr::studies {

/// Most cables a table holds (its records have a fixed size).
constexpr int kMaxTableCables = 16;

/// The grid of nodes at most `spacing` (m) apart spanning `box` (core::grid_over_box), with a
/// number of cells along each axis that is a multiple of `cells_multiple` (so that the grids
/// of 2 and 4 times its spacing are nested in it with cells_multiple = 4). x varies fastest.
/// @throws std::invalid_argument when the box is not finite or empty on an axis, a corner is
///         outside the robot's frame, or the spacing is not in (0, the box's smallest side].
/// `spacing_flag` names the spacing in messages (the command line's flag).
core::GridSpec make_table_grid(const core::Robot& robot, const core::AxisBox& box, double spacing, int cells_multiple = 1,
                               const std::string& spacing_flag = "--grid");

/// The grid with `factor` times g's spacing over the same box (g's cells a multiple of factor).
core::GridSpec coarser_grid(const core::AxisBox& box, const core::GridSpec& g, int factor);

/// The command at one pose: the correction of each cable (m; NaN for a cable outside the
/// commanded set of the three-cable model) and its planned tension (N).
struct TableRecord {
  double correction[kMaxTableCables];
  double tension[kMaxTableCables];
  std::int32_t set_code;   ///< the commanded set as 100 a + 10 b + c (1-based), 0 for every cable
  std::int32_t commanded;  ///< 1 where a command holds the platform
};

/// The compensated command at p_des by the robot's model: the three-cable model's commanded
/// set (core/compensation/three_cable_compensation.hpp) or every cable (--cables all, rigid platforms,
/// core/compensation/every_cable_compensation.hpp; no solve: the planned distribution).
TableRecord table_record(const core::Robot& robot, const core::Vec3& p_des, const core::EvaluationOptions& options);

struct CorrectionTable {
  core::AxisBox box;    ///< the box the nodes span
  core::GridSpec grid;  ///< its nodes
  int cables = 0;
  std::vector<TableRecord> records;  ///< one per node, x fastest
};

/// Every node's command, in parallel with the engine.
/// @throws std::invalid_argument for a robot of more than kMaxTableCables cables, or when the
///         table would exceed `memory_budget` bytes (the value and the limit named).
CorrectionTable build_correction_table(const core::Robot& robot, const core::AxisBox& box, const core::GridSpec& grid,
                                       const core::EvaluationOptions& options, const engine::EngineOptions& engine,
                                       double memory_budget);

/// The trilinear interpolation of the corrections at p; false when p is outside the grid or
/// a corner of its cell has no command or another set than the others.
bool interpolate_corrections(const CorrectionTable& table, const core::Vec3& p, TableRecord* out);

}  // namespace cdpr::studies
