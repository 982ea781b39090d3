#pragma once
// `cdpr study plane` for app/'s registry: the error over a horizontal plane, the comparisons
// in its summary supplied by whoever registers it (the paper's, in app/).

#include <functional>
#include <memory>
#include <nlohmann/json.hpp>

#include "studies/plane/plane_study.hpp"
#include "studies/study.hpp"

namespace cdpr::studies {

struct PlaneStudyHooks {
  /// summary.json of a run (none: plane_summary_json).
  std::function<nlohmann::json(const core::Robot&, const PlaneSummary&)> summary;
};

std::unique_ptr<Study> make_plane_study(PlaneStudyHooks hooks = {});

}  // namespace cdpr::studies
