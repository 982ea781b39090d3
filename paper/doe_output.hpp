#pragma once
// What `cdpr study doe` writes: summary.json, fig15_responses and fig16_effects.

#include <nlohmann/json.hpp>
#include <vector>

#include "paper/claims.hpp"
#include "paper/doe_study.hpp"

namespace cdpr::paper {

/// The experiment's summary with runs by test (test, joint, h, r_p, index, rw_max, ...),
/// the paper's values beside ours, and the claims of §4.1-4.2.
nlohmann::json doe_summary_json(const DoeResult& result, const std::vector<TestedClaim>& claims);

/// Writes `summary` as summary.json and the figures into ctx.out_dir; logs the effects and claims.
void write_doe(const studies::StudyContext& ctx, const DoeResult& result, const nlohmann::json& summary,
               const std::vector<TestedClaim>& claims);

}  // namespace cdpr::paper
