#pragma once
// Which pose error a response or a limit reads: the position error ||p - p_des|| (m, eq. 14)
// or a rigid platform's orientation error, the angle of R_des^T R (rad, MODEL.md §9).

#include "core/support/enum_names.hpp"
#include "studies/evaluation/point_record.hpp"

namespace cdpr::studies {

enum class ErrorMeasure { kPosition, kOrientation };

inline constexpr auto kErrorMeasureNames =
    core::enum_names(std::pair{ErrorMeasure::kPosition, "position"}, std::pair{ErrorMeasure::kOrientation, "orientation"});
static_assert(kErrorMeasureNames.complete(), "name every ErrorMeasure in kErrorMeasureNames");

inline std::string to_string(ErrorMeasure measure) { return kErrorMeasureNames.name(measure); }
/// @throws std::invalid_argument naming the choices.
inline ErrorMeasure parse_error_measure(const std::string& text) {
  return core::parse_enum(kErrorMeasureNames, text, "error measure");
}

/// The record's error of that measure: m, or rad.
inline double measured_error(const PointRecord& r, ErrorMeasure measure) {
  switch (measure) {
    case ErrorMeasure::kPosition: return r.error;
    case ErrorMeasure::kOrientation: return r.orientation_error;
  }
  return r.error;
}

}  // namespace cdpr::studies
