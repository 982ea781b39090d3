#include "studies/plan/responses/compensated_global_index_response.hpp"

#include <nlohmann/json.hpp>

#include "core/support/field_count.hpp"
#include "studies/compensation/compensated_errors.hpp"
#include "studies/index/global_index.hpp"
#include "studies/plan/plan_section.hpp"
#include "studies/plan/responses/box_region.hpp"
#include "studies/plan/responses/error_of.hpp"
#include "studies/plan/responses/response_context.hpp"
#include "studies/plan/responses/settings_json.hpp"

namespace cdpr::studies {

CompensatedGlobalIndexResponse CompensatedGlobalIndexResponse::parse(const Section& s) {
  CompensatedGlobalIndexResponse r;
  r.box = read_region(s);
  r.points = static_cast<std::size_t>(s.integer_or("points", static_cast<std::int64_t>(r.points), 8));
  r.of = read_error_measure(s);
  r.truth = TruthModel::parse(s);
  return r;
}

void CompensatedGlobalIndexResponse::validate(const ResponseCheck& check) const {
  require_measurable(of, check);
  if (box) require_inside_frame(*box, check);
  require_index_fits(IndexSettings{IndexRule::kGrid, points}, check);
  truth.validate(check);
}

void CompensatedGlobalIndexResponse::measure(const ResponseRun& run, ResponseValues* out) const {
  const core::GridSpec grid = index_grid(box ? *box : *run.domain.rw_c, points);
  const CompensatedErrors e = compensated_errors(run.ctx.robot, truth.draws(run.ctx.robot, run.ctx.options), grid.nodes(),
                                                 run.ctx.options, run.ctx.engine);
  log_failures(run.ctx.log, run.stage, e);
  out->values.push_back(of == ErrorMeasure::kOrientation ? e.mean_orientation_error : e.mean_error);
  out->index_solves += e.pairs;
}

static_assert(core::field_count<CompensatedGlobalIndexResponse>() == 4,
              "CompensatedGlobalIndexResponse::to_json: write every field");
nlohmann::json CompensatedGlobalIndexResponse::to_json() const {
  return {{"box", box ? json_of(*box) : nlohmann::json()}, {"points", points}, {"of", to_string(of)}, {"truth", truth.to_json()}};
}

void CompensatedGlobalIndexResponse::apply(const ResponseOverrides& overrides) {
  if (overrides.points > 0) points = overrides.points;
}

}  // namespace cdpr::studies
