#pragma once
// The orientation error of a rigid platform over a set of study points (MODEL.md §9), beside
// the position error the studies already aggregate.

#include <optional>
#include <vector>

#include "studies/evaluation/point_record.hpp"

namespace cdpr::studies {

struct OrientationErrors {
  double min = 0.0, max = 0.0, mean = 0.0;  ///< over the feasible points, rad
};

/// Over the feasible records of [begin, end) (all when end is 0); none when they are not a
/// rigid platform's or none is feasible.
std::optional<OrientationErrors> orientation_errors(const std::vector<PointRecord>& records, std::size_t begin = 0,
                                                    std::size_t end = 0);

}  // namespace cdpr::studies
