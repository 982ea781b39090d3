#pragma once
// V_L by an adaptive rule rather than by counting: the grid's cells are grouped into blocks
// of 2^level cells a side whose corner cells are solved. A block whose corners agree (the same
// status, every limit on the same side, the error's spread small) has its centre cell solved;
// when that agrees too, the block is filled in from the nine: trilinear in the corners,
// corrected by a bubble that takes the centre's error. Any other block is halved and its new
// corners solved, down to single cells. Cells are thus solved only where the error crosses a
// limit or the feasibility boundary. At one-cell blocks the rule is the count itself, so it
// differs from counting only where nine cells of a block agree but another inside it does not.

#include <cstddef>
#include <limits>
#include <optional>
#include <string>
#include <vector>

#include "studies/volume/cell_field.hpp"

namespace cdpr::studies {

struct AdaptiveRule {
  int coarse_level = 3;  ///< the first blocks are 2^level cells a side
  std::vector<double> limits;              ///< m: a block whose corners straddle one is halved
  std::vector<double> orientation_limits;  ///< rad
  /// Largest spread of the corners' errors in a block that is filled in (m, rad): keeps the
  /// interpolated error, and so R_V at limits other than the listed ones, close to solved.
  double spread = std::numeric_limits<double>::infinity();
  double orientation_spread = std::numeric_limits<double>::infinity();
  /// m: limits whose volumes the check estimates without refining for them (the R_V curve's).
  std::vector<double> estimated_limits;
};

/// The rule's own error estimate: one filled cell of every filled block (a quarter of the way
/// in), solved and compared with its fill, standing for the cells that block filled. Not
/// merged into the field.
struct AdaptiveCheck {
  std::size_t checked = 0;
  std::size_t filled = 0;            ///< cells filled in rather than solved
  double checked_weight = 0.0;       ///< the filled cells of the checked blocks
  std::size_t status_misplaced = 0;  ///< checked cells whose solved status differs from the fill
  /// Per limit, position limits, orientation limits, then the estimated limits: the filled
  /// cells of the checked blocks whose checked cell lies on the other side of it.
  std::vector<double> misplaced;
  double max_error_gap = 0.0;        ///< m: largest |filled - solved| error, both feasible
  double max_orientation_gap = 0.0;  ///< rad
  /// The estimated error of the volume at limit i, m^3: misplaced[i] / checked_weight * filled
  /// cells; 0 when no cell was filled; none when cells were filled but none could be checked.
  std::optional<double> volume_error(std::size_t i, double cell_volume) const;
};

/// @throws std::invalid_argument for a level outside [1, 10] or a negative spread.
void validate(const AdaptiveRule& rule);

/// The field by the adaptive rule; its batches are checkpointed as `name`_level<k>,
/// `name`_level<k>_centres and `name`_check. A batch's checkpoint goes once the batch is done,
/// so --resume solves the finished levels again and resumes the interrupted one: the points of
/// every batch, and so the result, are the same. `check` (optional) receives the estimate.
CellField adaptive_field(const StudyContext& ctx, const std::string& name, const core::GridSpec& grid,
                         const AdaptiveRule& rule, AdaptiveCheck* check);

}  // namespace cdpr::studies
