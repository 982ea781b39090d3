#include "studies/plan/responses/r_v_response.hpp"

#include <nlohmann/json.hpp>

#include "core/support/field_count.hpp"
#include "studies/plan/plan_section.hpp"
#include "studies/plan/responses/error_of.hpp"
#include "studies/plan/responses/response_context.hpp"
#include "studies/volume/volume_study.hpp"

namespace cdpr::studies {

RVResponse RVResponse::parse(const Section& s) {
  RVResponse r;
  r.limit = s.number("limit");
  r.cell = s.number_or("cell", r.cell);
  if (!(r.limit >= 0.0)) fail(s.source(), s.require("limit"), s.key("limit"), "must be >= 0 (m)");
  if (!(r.cell > 0.0)) fail(s.source(), s.require("cell"), s.key("cell"), "must be > 0 (m)");
  r.of = read_error_measure(s);
  if (const std::optional<std::string> rule = s.optional_text("rule")) {
    try {
      r.rule = parse_volume_rule(*rule);
    } catch (const std::invalid_argument& e) {
      fail(s.source(), s.require("rule"), s.key("rule"), e.what());
    }
  }
  return r;
}

// R_V at the one limit: no convergence check, no curve, no CSV.
VolumeSettings RVResponse::volume() const {
  VolumeSettings settings;
  // The position limit is always asked for (the volume study needs one); the orientation's when of = orientation.
  settings.limits = {of == ErrorMeasure::kPosition ? limit : 0.0};
  if (of == ErrorMeasure::kOrientation) settings.orientation_limits = {limit};
  settings.spacing = cell;
  settings.convergence_check = false;
  settings.write_csv = false;
  settings.curve_max = 0.0;
  settings.rule = rule;
  return settings;
}

void RVResponse::validate(const ResponseCheck& check) const {
  require_measurable(of, check);
  check_as(check.what, [&] { studies::validate(check.ctx, volume()); });
}

void RVResponse::measure(const ResponseRun& run, ResponseValues* out) const {
  const VolumeSummary s = compute_volume(run.ctx, volume()).summary;
  out->values.push_back((of == ErrorMeasure::kOrientation ? s.orientation_limits : s.limits).front().R_V);
}

static_assert(core::field_count<RVResponse>() == 4, "RVResponse::to_json: write every field");
nlohmann::json RVResponse::to_json() const {
  return {{"limit", limit}, {"cell", cell}, {"of", to_string(of)}, {"rule", to_string(rule)}};
}

}  // namespace cdpr::studies
