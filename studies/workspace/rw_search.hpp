#pragma once
// How RW_max finds the feasible nodes of its grid: every node solved, or each column's run
// of feasible nodes found from its neighbours' (core/workspace/column_search.hpp).

#include <string>

#include "core/support/enum_names.hpp"

namespace cdpr::studies {

enum class RwSearch {
  kColumns,     ///< a few probes per column: the same box when each column's feasible nodes are one run
  kExhaustive,  ///< every node of the grid solved
};

inline constexpr auto kRwSearchNames =
    core::enum_names(std::pair{RwSearch::kColumns, "columns"}, std::pair{RwSearch::kExhaustive, "exhaustive"});
static_assert(kRwSearchNames.complete(), "name every RwSearch in kRwSearchNames");

/// "columns", "exhaustive".
inline std::string to_string(RwSearch search) { return kRwSearchNames.name(search); }
/// @throws std::invalid_argument for another name, naming the choices.
inline RwSearch parse_rw_search(const std::string& text) { return core::parse_enum(kRwSearchNames, text, "RW_max search"); }

}  // namespace cdpr::studies
