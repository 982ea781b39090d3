#pragma once
// What a user quotes in a bug report or a paper: the version of cdpr, the git commit it was
// built from when known, the compiler and the build type. Printed by `cdpr --version` and
// written into every summary.json.

#include <nlohmann/json.hpp>
#include <string>

namespace cdpr::engine {

struct VersionInfo {
  std::string version;     ///< "0.1.0", the project's version (CMakeLists.txt)
  std::string commit;      ///< the git commit's short hash, "+dirty" with local changes; "unknown" outside git
  std::string compiler;    ///< "GNU 12.2.0"
  std::string build_type;  ///< "Release"
};

const VersionInfo& version_info();

/// "cdpr 0.1.0 (git 1a2b3c4), GNU 12.2.0, Release".
std::string version_line();

/// {"version", "commit", "compiler", "build_type"}, for summary.json.
nlohmann::json version_json();

}  // namespace cdpr::engine
