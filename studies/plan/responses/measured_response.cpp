#include "studies/plan/responses/measured_response.hpp"

#include <nlohmann/json.hpp>
#include <stdexcept>

#include "core/support/field_count.hpp"

namespace cdpr::studies {

MeasuredResponse MeasuredResponse::parse(const Section&) { return {}; }

void MeasuredResponse::measure(const ResponseRun&, ResponseValues*) const {
  throw std::invalid_argument("a measured response (kind = \"measured\") is not computed: write the run sheet with "
                              "`cdpr run PLAN --design-only`, then analyse the lab's values with `cdpr analyze PLAN "
                              "--responses FILE.csv`");
}

static_assert(core::field_count<MeasuredResponse>() == 0, "MeasuredResponse::to_json: write every field");
nlohmann::json MeasuredResponse::to_json() const { return nlohmann::json::object(); }

}  // namespace cdpr::studies
