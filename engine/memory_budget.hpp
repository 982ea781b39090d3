#pragma once
// A run refuses to start when what it would hold in memory exceeds a stated budget, rather
// than ending in std::bad_alloc minutes later.

#include <cstddef>
#include <string>

namespace cdpr::engine {

/// Default budget of one point set (the points and their records), bytes: 4 GiB.
constexpr double kDefaultMemoryBudget = 4.0 * 1024 * 1024 * 1024;

/// @throws std::invalid_argument naming `what`, its item count, the memory it would take
///         and the budget, when items * bytes_per_item > budget. `items` is a double so that
///         a product of grid sizes cannot overflow before it is checked.
void require_memory(const std::string& what, double items, double bytes_per_item, double budget);

}  // namespace cdpr::engine
