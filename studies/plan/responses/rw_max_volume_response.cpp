#include "studies/plan/responses/rw_max_volume_response.hpp"

#include <nlohmann/json.hpp>

#include "core/support/field_count.hpp"
#include "studies/plan/responses/response_context.hpp"

namespace cdpr::studies {

RwMaxVolumeResponse RwMaxVolumeResponse::parse(const Section&) { return {}; }

void RwMaxVolumeResponse::validate(const ResponseCheck&) const {}

void RwMaxVolumeResponse::measure(const ResponseRun& run, ResponseValues* out) const {
  out->values.push_back(run.workspace.rw_max ? run.workspace.rw_max->volume() : 0.0);
}

static_assert(core::field_count<RwMaxVolumeResponse>() == 0, "RwMaxVolumeResponse::to_json: write every field");
nlohmann::json RwMaxVolumeResponse::to_json() const { return nlohmann::json::object(); }

}  // namespace cdpr::studies
