#pragma once
// `cdpr study path` for app/'s registry: the error along a straight path, its endpoints and
// the comparisons in its summary supplied by whoever registers it (the paper's, in app/).

#include <functional>
#include <memory>
#include <nlohmann/json.hpp>
#include <optional>
#include <utility>

#include "studies/path/path_study.hpp"
#include "studies/study.hpp"

namespace cdpr::studies {

struct PathStudyHooks {
  /// The robot's default endpoints, when it has some (none: --from and --to are required).
  std::function<std::optional<std::pair<core::Vec3, core::Vec3>>(const core::Robot&)> default_path;
  /// summary.json of a run (none: path_summary_json).
  std::function<nlohmann::json(const core::Robot&, const PathSummary&)> summary;
};

std::unique_ptr<Study> make_path_study(PathStudyHooks hooks = {});

}  // namespace cdpr::studies
