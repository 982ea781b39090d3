#pragma once
// `cdpr study volume` for app/'s registry: error-limited volumes V_L and R_V, the default
// limits and the comparisons in the summary supplied by whoever registers it (the paper's).

#include <functional>
#include <memory>
#include <nlohmann/json.hpp>

#include "studies/study.hpp"
#include "studies/volume/volume_study.hpp"

namespace cdpr::studies {

struct VolumeStudyHooks {
  VolumeSettings defaults;  ///< before the command line's options
  /// summary.json of a run (none: volume_summary_json).
  std::function<nlohmann::json(const core::Robot&, const VolumeSummary&)> summary;
};

std::unique_ptr<Study> make_volume_study(VolumeStudyHooks hooks = {});

}  // namespace cdpr::studies
