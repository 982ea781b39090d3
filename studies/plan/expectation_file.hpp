#pragma once
// A plan file's [[expect]] table (TOML): one check, its tolerance, and what it names.

#include "studies/plan/plan_expectation.hpp"
#include "studies/plan/plan_section.hpp"

namespace cdpr::studies {

/// One [[expect]] table. @throws std::invalid_argument "FILE:LINE:COLUMN: expect[i].KEY: ..."
/// for an unknown key, two checks in one table, a missing tolerance or a malformed value.
PlanExpectation parse_expectation(const Section& s);

}  // namespace cdpr::studies
