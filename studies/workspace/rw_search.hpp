#pragma once
// How RW_max finds the feasible nodes of its grid: every node solved, or each column's run
// of feasible nodes found from its neighbours' (core/column_search.hpp).

#include <string>

namespace cdpr::studies {

enum class RwSearch {
  kColumns,     ///< a few probes per column: the same box when each column's feasible nodes are one run
  kExhaustive,  ///< every node of the grid solved
};

/// "columns", "exhaustive".
std::string to_string(RwSearch search);
/// @throws std::invalid_argument for another name, naming the choices.
RwSearch parse_rw_search(const std::string& text);

}  // namespace cdpr::studies
