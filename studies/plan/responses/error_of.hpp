#pragma once
// The `of` key of the responses that read a pose error: "position" (the default, m) or, for a
// rigid platform, "orientation" (rad, MODEL.md §9).

#include "studies/evaluation/error_measure.hpp"
#include "studies/plan/plan_section.hpp"
#include "studies/plan/responses/response_context.hpp"

namespace cdpr::studies {

/// of = "position" | "orientation"; position when absent.
ErrorMeasure read_error_measure(const Section& s);

/// @throws std::invalid_argument when the orientation error is asked of a point mass.
void require_measurable(ErrorMeasure of, const ResponseCheck& check);

}  // namespace cdpr::studies
