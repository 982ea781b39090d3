#pragma once
// The paper's reported values (MODEL.md §7, "What the paper reports"), to print beside ours.
// They are for comparison, never for tuning.

#include <optional>
#include <string>

#include "core/robot.hpp"

namespace cdpr::studies::paper {

/// Fig. 12 at z = 2.5 m: error at the centre and at the far end of the range, m.
struct PlaneRange {
  double centre;   ///< SR: the minimum (at the centre); CDPR4_DR: the maximum (at the centre)
  double extreme;  ///< SR: the maximum (towards the corners); CDPR4_DR: the minimum (corners)
};
std::optional<PlaneRange> fig12(const std::string& robot, core::Joint joint);

/// Fig. 13: R_V for a limit (0.05 or 0.15 m); SR at 0.05 m is 0 (no V_L).
std::optional<double> fig13_rv(const std::string& robot, core::Joint joint, double limit);

/// §3.3.1: lengths of the paper's paths, m (6.61 for CDPR3, 7.07 for CDPR4).
std::optional<double> path_length(const std::string& robot);

}  // namespace cdpr::studies::paper
