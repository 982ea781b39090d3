#pragma once
// Which build of cdpr wrote a checkpoint: its version, compiler and build type. Another
// build may round differently, so its checkpoints are refused rather than mixed in.

#include <cstdint>
#include <string>

namespace cdpr::engine {

/// "cdpr 0.1.0, GNU 12.2.0, Release" (with ", sanitized" for CDPR_SANITIZE builds).
std::string build_description();
/// FNV-1a of build_description().
std::uint64_t build_id();

}  // namespace cdpr::engine
