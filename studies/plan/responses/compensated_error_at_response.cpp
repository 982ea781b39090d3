#include "studies/plan/responses/compensated_error_at_response.hpp"

#include <nlohmann/json.hpp>

#include "core/support/field_count.hpp"
#include "studies/compensation/compensated_errors.hpp"
#include "studies/plan/responses/error_of.hpp"
#include "studies/plan/responses/pose_list.hpp"
#include "studies/plan/responses/response_context.hpp"
#include "studies/plan/responses/settings_json.hpp"

namespace cdpr::studies {

CompensatedErrorAtResponse CompensatedErrorAtResponse::parse(const Section& s) {
  return {read_poses(s), read_error_measure(s), TruthModel::parse(s)};
}

void CompensatedErrorAtResponse::validate(const ResponseCheck& check) const {
  require_measurable(of, check);
  require_poses_inside(poses, check);
  truth.validate(check);
}

void CompensatedErrorAtResponse::measure(const ResponseRun& run, ResponseValues* out) const {
  const CompensatedErrors e = compensated_errors(run.ctx.robot, truth.draws(run.ctx.robot, run.ctx.options), poses,
                                                 run.ctx.options, run.ctx.engine);
  log_failures(run.ctx.log, run.stage, e);
  out->values.push_back(of == ErrorMeasure::kOrientation ? e.mean_orientation_error : e.mean_error);
}

static_assert(core::field_count<CompensatedErrorAtResponse>() == 3, "CompensatedErrorAtResponse::to_json: write every field");
nlohmann::json CompensatedErrorAtResponse::to_json() const {
  return {{"poses", json_of(poses)}, {"of", to_string(of)}, {"truth", truth.to_json()}};
}

}  // namespace cdpr::studies
