#pragma once
// `cdpr check`: the paper's qualitative conclusions, asserted with stated tolerances on a
// reduced-resolution run. Each check prints its value and tolerance; any failure fails.

#include <nlohmann/json.hpp>
#include <ostream>
#include <string>
#include <vector>

#include "studies/study_context.hpp"

namespace cdpr::studies {

struct CheckSettings {
  std::size_t points = 8000;  ///< N of every global index (20^3)
  double rw_spacing = 0.1;    ///< m
  int n_map = 12;             ///< (r_p, h) map resolution
  int n_e = 8;                ///< values of E
  std::string flip_effect;    ///< negate this effect before checking (to show a check fails)
};

struct ConclusionCheck {
  std::string name;
  bool holds = false;
  std::string detail;  ///< the value and the tolerance
};

/// Slopes of D_SR and D_DR measured by `cdpr study optimum` at full resolution (N = 250 000,
/// RW spacing 0.05 m, 12 x 12 map) on the development machine; the reduced run must stay
/// within kSlopeTolerance of them.
constexpr double kFullResolutionSlopeSR = 2.234;
constexpr double kFullResolutionSlopeDR = 1.198;
constexpr double kSlopeTolerance = 0.25;

/// Checks the conclusions on the summaries of the doe, optimum and young studies.
std::vector<ConclusionCheck> check_conclusions(const nlohmann::json& doe, const nlohmann::json& optimum,
                                               const nlohmann::json& young, const std::string& flip_effect = {});

/// Runs the three studies at reduced resolution in ctx.out_dir and checks them; prints every
/// check. Returns true when all hold.
bool run_conclusion_checks(const StudyContext& ctx, const CheckSettings& settings, std::ostream& out);

}  // namespace cdpr::studies
