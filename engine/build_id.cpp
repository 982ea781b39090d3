#include "engine/build_id.hpp"

#include "engine/hash.hpp"
#include "engine/version.hpp"

namespace cdpr::engine {

std::string build_description() {
#ifdef CDPR_SANITIZED
  const char* sanitized = ", sanitized";
#else
  const char* sanitized = "";
#endif
  // Not the git commit: a checkpoint stays valid across commits of the same build.
  const VersionInfo& v = version_info();
  return "cdpr " + v.version + ", " + v.compiler + ", " + v.build_type + sanitized;
}

std::uint64_t build_id() {
  const std::string d = build_description();
  return fnv1a(d.data(), d.size());
}

}  // namespace cdpr::engine
