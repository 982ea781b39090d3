#pragma once
// Tested claims at the edges: JSON and log lines.

#include <nlohmann/json.hpp>
#include <ostream>
#include <vector>

#include "paper/claims.hpp"

namespace cdpr::paper {

/// [{"check": name, "holds": holds, "detail": detail}, ...]: a study's "checks".
nlohmann::json checks_json(const std::vector<TestedClaim>& claims);

/// The same with "source", "asserted" (cdpr check fails when it does not hold) and, when
/// not asserted, "differs" (why our reproduction does not reproduce it).
nlohmann::json claims_json(const std::vector<TestedClaim>& claims);

/// "[holds] name: detail" or "[DOES NOT HOLD] ..." per claim.
void log_claims(std::ostream& log, const std::vector<TestedClaim>& claims);

}  // namespace cdpr::paper
