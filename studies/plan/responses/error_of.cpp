#include "studies/plan/responses/error_of.hpp"

#include <stdexcept>

namespace cdpr::studies {

ErrorMeasure read_error_measure(const Section& s) {
  const std::optional<std::string> of = s.optional_text("of");
  if (!of) return ErrorMeasure::kPosition;
  try {
    return parse_error_measure(*of);
  } catch (const std::invalid_argument& e) {
    fail(s.source(), s.require("of"), s.key("of"), e.what());
  }
}

void require_measurable(ErrorMeasure of, const ResponseCheck& check) {
  if (of == ErrorMeasure::kOrientation && !check.ctx.robot.rigid_platform()) {
    throw std::invalid_argument(check.what + ": of = \"orientation\" needs a rigid platform; robot \"" +
                                check.ctx.robot.name + "\" is a point mass");
  }
}

}  // namespace cdpr::studies
