#include "studies/plan/responses/max_error_response.hpp"

#include <limits>
#include <nlohmann/json.hpp>

#include "core/support/field_count.hpp"
#include "studies/index/global_index.hpp"
#include "studies/plan/plan_section.hpp"
#include "studies/plan/responses/box_region.hpp"
#include "studies/plan/responses/error_of.hpp"
#include "studies/plan/responses/response_context.hpp"
#include "studies/plan/responses/settings_json.hpp"

namespace cdpr::studies {

MaxErrorResponse MaxErrorResponse::parse(const Section& s) {
  MaxErrorResponse r;
  const std::optional<core::AxisBox> box = read_region(s);
  if (!box) fail(s.source(), s.require("region"), s.key("region"), "max_error needs a box");
  r.box = *box;
  r.points = static_cast<std::size_t>(s.integer_or("points", static_cast<std::int64_t>(r.points), 8));
  r.of = read_error_measure(s);
  return r;
}

void MaxErrorResponse::validate(const ResponseCheck& check) const {
  require_measurable(of, check);
  require_inside_frame(box, check);
  require_index_fits(grid(), check);
}

void MaxErrorResponse::measure(const ResponseRun& run, ResponseValues* out) const {
  const std::vector<PointRecord> records = run.ctx.evaluate(run.stage, index_grid(box, points).nodes());
  double largest = std::numeric_limits<double>::quiet_NaN();
  for (const PointRecord& p : records) {
    if (p.feasible() && !(measured_error(p, of) <= largest)) largest = measured_error(p, of);
  }
  out->values.push_back(largest);
}

static_assert(core::field_count<MaxErrorResponse>() == 3, "MaxErrorResponse::to_json: write every field");
nlohmann::json MaxErrorResponse::to_json() const { return {{"box", json_of(box)}, {"points", points}, {"of", to_string(of)}}; }

void MaxErrorResponse::apply(const ResponseOverrides& overrides) {
  if (overrides.points > 0) points = overrides.points;
}

}  // namespace cdpr::studies

