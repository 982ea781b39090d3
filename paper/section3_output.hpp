#pragma once
// What `cdpr study section3` writes beside its sub-studies: summary.json and the figures
// that put the four robots side by side (Fig. 10, 11, 14).

#include <nlohmann/json.hpp>
#include <vector>

#include "paper/claims.hpp"
#include "paper/section3.hpp"

namespace cdpr::paper {

/// configurations (each sub-study's summary), plane_comparison, checks.
nlohmann::json section3_summary_json(const Section3Result& result, const std::vector<TestedClaim>& claims);

/// Writes `summary` as summary.json and the figures into ctx.out_dir; logs the claims.
void write_section3(const studies::StudyContext& ctx, const Section3Result& result, const nlohmann::json& summary,
                    const std::vector<TestedClaim>& claims);

}  // namespace cdpr::paper
