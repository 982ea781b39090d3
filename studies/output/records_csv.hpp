#pragma once
// CSV of study points: one row per point (p_des, p, error, set, tensions, status).

#include <string>
#include <vector>

#include "studies/evaluation/point_record.hpp"

namespace cdpr::studies {

/// Writes the records; `leading` (optional) adds one named column first (e.g. the arc length
/// s along a path). @throws std::runtime_error when the file cannot be written.
void write_records_csv(const std::string& path, const std::vector<PointRecord>& records,
                       const std::string& leading_name = {},
                       const std::vector<double>& leading = {});

}  // namespace cdpr::studies
