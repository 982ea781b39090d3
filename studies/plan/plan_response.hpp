#pragma once
// A response of a plan: its name and its kind's settings. The kinds are listed once, here:
// each is a struct of responses/ (what one is: responses/response_kind.hpp).

#include <nlohmann/json_fwd.hpp>
#include <string>
#include <variant>
#include <vector>

#include "studies/plan/responses/compensated_error_at_response.hpp"
#include "studies/plan/responses/compensated_global_index_response.hpp"
#include "studies/plan/responses/errors_at_response.hpp"
#include "studies/plan/responses/expression_response.hpp"
#include "studies/plan/responses/global_index_response.hpp"
#include "studies/plan/responses/max_error_response.hpp"
#include "studies/plan/responses/mean_error_at_response.hpp"
#include "studies/plan/responses/measured_response.hpp"
#include "studies/plan/responses/path_reach_response.hpp"
#include "studies/plan/responses/r_v_response.hpp"
#include "studies/plan/responses/rw_max_volume_response.hpp"

namespace cdpr::studies {

/// Every response kind, one alternative each, in the order the messages list them: the
/// plan file's reader finds a kind by its kKind here, and every function of a response is
/// its kind's, through std::visit.
using ResponseSettings = std::variant<GlobalIndexResponse, RwMaxVolumeResponse, MaxErrorResponse, RVResponse,
                                      ErrorsAtResponse, MeanErrorAtResponse, PathReachResponse, ExpressionResponse,
                                      CompensatedGlobalIndexResponse, CompensatedErrorAtResponse, MeasuredResponse>;

struct PlanResponse {
  std::string name;
  ResponseSettings settings;

  /// Its kind's name in plan files: "global_index", ...
  std::string kind() const;
  /// The names of its values: `name`, or its kind's (errors_at: name[1], name[2], ...).
  std::vector<std::string> value_names() const;
  /// The SI unit of its values, as runs.csv holds them: "m", "rad", "m^3", "1"; "" for an
  /// expression.
  std::string unit() const;
  ResponseNeeds needs() const;
  /// @throws std::invalid_argument naming the response: a region, pose or path outside the
  ///         robot's frame, a grid beyond the memory budget, an expression that does not parse.
  void validate(const ResponseCheck& check) const;
  /// Appends its values (value_names()) at a run.
  void measure(const ResponseRun& run, ResponseValues* out) const;
  /// {"name", "kind", "settings": every field of its kind}: what its measure depends on.
  nlohmann::json to_json() const;
  void apply(const ResponseOverrides& overrides);
};

/// The kinds' names, in the order of ResponseSettings.
std::vector<std::string> response_kinds();

/// Reads a [[response]] table: its name, its kind (the nearest one named when unknown) and
/// that kind's keys. @throws std::invalid_argument "FILE:LINE:COLUMN: KEY: ..."
PlanResponse parse_response(const Section& s);

}  // namespace cdpr::studies
