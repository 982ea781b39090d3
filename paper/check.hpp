#pragma once
// `cdpr check`: the paper's claims of §4-5 at reduced resolution. Each prints its value and
// tolerance; any asserted claim that fails makes the check fail.

#include <ostream>
#include <string>

#include "core/workspace/largest_box.hpp"
#include "paper/optimum_study.hpp"
#include "studies/workspace/workspace_study.hpp"
#include "studies/index/index_settings.hpp"
#include "studies/study_context.hpp"

namespace cdpr::paper {

struct CheckSettings {
  studies::IndexSettings index{studies::IndexRule::kGrid, 8000};  ///< of every global index (N = 20^3)
  studies::WorkspaceSettings rw_max{0.1};  ///< every RW_max search, 0.1 m grid
  Locus locus = Locus::kPerH;  ///< as `cdpr study paper` (docs/conventions.md)
  int n_map = 12;             ///< (r_p, h) map resolution
  int n_e = 8;                ///< values of E
  std::string flip_effect;    ///< negate this effect before checking (to show a check fails)
};

/// @throws std::invalid_argument for a bad setting or an unknown --flip-effect, before any work.
void validate(const studies::StudyContext& ctx, const CheckSettings& settings);

/// Runs the doe, optimum and young studies at reduced resolution in ctx.out_dir, tests the
/// claims and prints every one. Returns true when every asserted claim holds.
bool run_check(const studies::StudyContext& ctx, const CheckSettings& settings, std::ostream& out);

}  // namespace cdpr::paper
