#pragma once
// Candidate three-cable sets (MODEL.md §5).

#include <vector>

#include "core/degm_problem.hpp"

namespace cdpr::core {

/// For m = 3, the one set {0, 1, 2}. For m >= 4, every triple of cables whose top-view
/// triangle contains the top view of p_des (edges included, within 1e-9 m), in
/// lexicographic order; for CDPR4 these are among A1A2A3, A1A2A4, A1A3A4, A2A3A4.
std::vector<CableSet> candidate_sets(const Robot& robot, const Vec3& p_des);

/// "A234"-style label of a set (1-based cable numbers).
std::string set_label(const CableSet& set);

}  // namespace cdpr::core
