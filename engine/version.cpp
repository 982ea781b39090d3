#include "engine/version.hpp"

#include "engine/git_commit.hpp"  // generated at every build by cmake/git_commit.cmake

#ifndef CDPR_VERSION
#define CDPR_VERSION "unknown"
#endif
#ifndef CDPR_COMPILER
#define CDPR_COMPILER "unknown compiler"
#endif
#ifndef CDPR_BUILD_TYPE
#define CDPR_BUILD_TYPE "unknown build type"
#endif

namespace cdpr::engine {

const VersionInfo& version_info() {
  static const VersionInfo info{CDPR_VERSION, kGitCommit, CDPR_COMPILER, CDPR_BUILD_TYPE};
  return info;
}

std::string version_line() {
  const VersionInfo& v = version_info();
  return "cdpr " + v.version + " (git " + v.commit + "), " + v.compiler + ", " + v.build_type;
}

nlohmann::json version_json() {
  const VersionInfo& v = version_info();
  return {{"version", v.version}, {"commit", v.commit}, {"compiler", v.compiler}, {"build_type", v.build_type}};
}

}  // namespace cdpr::engine
