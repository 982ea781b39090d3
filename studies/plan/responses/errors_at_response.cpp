#include "studies/plan/responses/errors_at_response.hpp"

#include <limits>
#include <nlohmann/json.hpp>

#include "core/support/field_count.hpp"
#include "studies/plan/responses/pose_list.hpp"
#include "studies/plan/responses/error_of.hpp"
#include "studies/plan/responses/response_context.hpp"
#include "studies/plan/responses/settings_json.hpp"

namespace cdpr::studies {

ErrorsAtResponse ErrorsAtResponse::parse(const Section& s) { return {read_poses(s), read_error_measure(s)}; }

void ErrorsAtResponse::validate(const ResponseCheck& check) const {
  require_measurable(of, check);
  require_poses_inside(poses, check);
}

void ErrorsAtResponse::measure(const ResponseRun& run, ResponseValues* out) const {
  for (const PointRecord& p : run.ctx.evaluate(run.stage, poses)) {
    out->values.push_back(p.feasible() ? measured_error(p, of) : std::numeric_limits<double>::quiet_NaN());
  }
}

std::vector<std::string> ErrorsAtResponse::value_names(const std::string& name) const {
  std::vector<std::string> names;
  for (std::size_t i = 0; i < poses.size(); ++i) names.push_back(name + "[" + std::to_string(i + 1) + "]");
  return names;
}

static_assert(core::field_count<ErrorsAtResponse>() == 2, "ErrorsAtResponse::to_json: write every field");
nlohmann::json ErrorsAtResponse::to_json() const { return {{"poses", json_of(poses)}, {"of", to_string(of)}}; }

}  // namespace cdpr::studies
