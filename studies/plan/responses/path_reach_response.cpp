#include "studies/plan/responses/path_reach_response.hpp"

#include <nlohmann/json.hpp>

#include "core/support/field_count.hpp"
#include "studies/path/path_study.hpp"
#include "studies/plan/plan_section.hpp"
#include "studies/plan/responses/response_context.hpp"
#include "studies/plan/responses/settings_json.hpp"

namespace cdpr::studies {

PathReachResponse PathReachResponse::parse(const Section& s) {
  PathReachResponse r;
  r.from = s.point("from");
  r.to = s.point("to");
  r.spacing = s.number_or("spacing", r.spacing);
  if (!(r.spacing > 0.0)) fail(s.source(), s.require("spacing"), s.key("spacing"), "must be > 0 (m)");
  return r;
}

PathSettings PathReachResponse::path() const { return {from, to, spacing}; }

void PathReachResponse::validate(const ResponseCheck& check) const {
  check_as(check.what, [&] { studies::validate(check.ctx, path()); });
}

void PathReachResponse::measure(const ResponseRun& run, ResponseValues* out) const {
  out->values.push_back(compute_path(run.ctx, path()).summary.reached_length);
}

static_assert(core::field_count<PathReachResponse>() == 3, "PathReachResponse::to_json: write every field");
nlohmann::json PathReachResponse::to_json() const {
  return {{"from", json_of(from)}, {"to", json_of(to)}, {"spacing", spacing}};
}

}  // namespace cdpr::studies
