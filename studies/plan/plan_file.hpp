#pragma once
// Plan files (TOML): read and check the whole file into a Plan before any work, with the
// file, line and column of every mistake. The keys are in docs/plans.md and
// plans/*.toml.

#include <string>

#include "studies/plan/plan.hpp"

namespace cdpr::studies {

/// Parses plan text; `source` names it in messages and locates a relative robot file.
/// @throws std::invalid_argument "FILE:LINE:COLUMN: KEY: what is wrong (what is allowed)"
///         for malformed TOML, an unknown key (with the nearest known one), a missing or
///         mistyped value.
Plan parse_plan(const std::string& text, const std::string& source);

/// Reads and parses a plan file. @throws std::invalid_argument (also when unreadable).
Plan load_plan_file(const std::string& path);

}  // namespace cdpr::studies
