#pragma once
// RW_max (MODEL.md §6, paper §4.1.1): the largest box with faces parallel to the frame
// whose grid nodes are all feasible, of a shape a designer asks for, chosen by a stated
// rule among boxes of equal volume so that a symmetric robot gets a symmetric box.

#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "core/support/enum_names.hpp"
#include "core/workspace/workspace.hpp"

namespace cdpr::core {

/// The shapes RW_max may take.
enum class BoxShape {
  kFree,           ///< any box
  kCentred,        ///< centred on the frame's vertical axis (top view)
  kCentredSquare,  ///< centred, with equal sides in top view (to the grid spacing)
};

/// "free", "centred", "centred_square".
inline constexpr auto kBoxShapeNames = enum_names(std::pair{BoxShape::kFree, "free"}, std::pair{BoxShape::kCentred, "centred"},
                                                 std::pair{BoxShape::kCentredSquare, "centred_square"});
static_assert(kBoxShapeNames.complete(), "name every BoxShape in kBoxShapeNames");

inline std::string to_string(BoxShape shape) { return kBoxShapeNames.name(shape); }
/// @throws std::invalid_argument for another name.
inline BoxShape parse_box_shape(const std::string& text) { return parse_enum(kBoxShapeNames, text, "box shape"); }

/// Inclusive node ranges of a box in a grid.
struct GridBox {
  std::array<int, 3> lo{}, hi{};
};

struct BoxSearch {
  BoxShape shape = BoxShape::kFree;
  Eigen::Vector2d axis = Eigen::Vector2d::Zero();  ///< the frame's vertical axis, top view, m
};

/// The box of nodes, all flagged in `mask` (size grid.size()), of the largest volume
/// prod_k (hi_k - lo_k) spacing_k with the requested shape; nothing when no box of that
/// shape spans two nodes on every axis. Centred: the box's centre is the grid point nearest
/// the axis (to half a spacing); square: its top-view sides differ by at most one spacing.
/// Among boxes of equal volume (compared exactly, in grid intervals) the rule is: the centre
/// nearest the axis in top view, then the most even top view (smallest |width_x - width_y|),
/// then the smallest corners in (z, y, x) order (lower corner first). For each pair of layers
/// z0 <= z1 the layers in between are AND-ed and the best rectangle of the 2-D mask found:
/// O(nz^2 nx ny).
std::optional<GridBox> largest_box(const GridSpec& grid, const std::vector<std::uint8_t>& mask,
                                   const BoxSearch& search = {});

/// The box spanned by a GridBox, in metres.
AxisBox to_axis_box(const GridSpec& grid, const GridBox& box);

}  // namespace cdpr::core
