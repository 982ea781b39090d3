#include "studies/plan/responses/mean_error_at_response.hpp"

#include <limits>
#include <nlohmann/json.hpp>

#include "core/support/field_count.hpp"
#include "studies/plan/responses/pose_list.hpp"
#include "studies/plan/responses/error_of.hpp"
#include "studies/plan/responses/response_context.hpp"
#include "studies/plan/responses/settings_json.hpp"

namespace cdpr::studies {

MeanErrorAtResponse MeanErrorAtResponse::parse(const Section& s) { return {read_poses(s), read_error_measure(s)}; }

void MeanErrorAtResponse::validate(const ResponseCheck& check) const {
  require_measurable(of, check);
  require_poses_inside(poses, check);
}

void MeanErrorAtResponse::measure(const ResponseRun& run, ResponseValues* out) const {
  double sum = 0.0;
  std::size_t feasible = 0;
  for (const PointRecord& p : run.ctx.evaluate(run.stage, poses)) {
    if (p.feasible()) sum += measured_error(p, of), ++feasible;
  }
  out->values.push_back(feasible ? sum / static_cast<double>(feasible) : std::numeric_limits<double>::quiet_NaN());
}

static_assert(core::field_count<MeanErrorAtResponse>() == 2, "MeanErrorAtResponse::to_json: write every field");
nlohmann::json MeanErrorAtResponse::to_json() const { return {{"poses", json_of(poses)}, {"of", to_string(of)}}; }

}  // namespace cdpr::studies
