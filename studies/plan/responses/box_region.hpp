#pragma once
// The box a response measures over (global_index, max_error): read from its region key,
// checked inside the robot's frame, and the index grid over it checked against the memory
// budget.

#include <optional>

#include "core/workspace/workspace.hpp"
#include "studies/index/index_settings.hpp"

namespace cdpr::studies {

class Section;
struct ResponseCheck;

/// region = "rw_c" (nullopt) or a box { min = [x, y, z], max = [x, y, z] }.
/// @throws std::invalid_argument, located, for anything else or an empty box.
std::optional<core::AxisBox> read_region(const Section& s);

/// @throws std::invalid_argument "WHAT: its box is not inside the frame's bounding box ...".
void require_inside_frame(const core::AxisBox& box, const ResponseCheck& check);

/// @throws std::invalid_argument "WHAT: ..." for settings out of their limits (index_settings.hpp)
///         or nodes beyond the memory budget.
void require_index_fits(const IndexSettings& index, const ResponseCheck& check);

}  // namespace cdpr::studies
