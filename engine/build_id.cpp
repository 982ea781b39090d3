#include "engine/build_id.hpp"

#include "engine/hash.hpp"

#ifndef CDPR_BUILD_DESCRIPTION
#define CDPR_BUILD_DESCRIPTION "cdpr (unknown build)"
#endif

namespace cdpr::engine {

std::string build_description() { return CDPR_BUILD_DESCRIPTION; }

std::uint64_t build_id() {
  const std::string d = build_description();
  return fnv1a(d.data(), d.size());
}

}  // namespace cdpr::engine
