#include "studies/workspace/rw_search.hpp"

#include <fmt/format.h>

#include <stdexcept>

namespace cdpr::studies {

std::string to_string(RwSearch search) {
  switch (search) {
    case RwSearch::kColumns: return "columns";
    case RwSearch::kExhaustive: return "exhaustive";
  }
  throw std::logic_error("unknown RW_max search");
}

RwSearch parse_rw_search(const std::string& text) {
  for (RwSearch search : {RwSearch::kColumns, RwSearch::kExhaustive}) {
    if (text == to_string(search)) return search;
  }
  throw std::invalid_argument(fmt::format("RW_max search \"{}\" is not one of columns, exhaustive", text));
}

}  // namespace cdpr::studies
