#include "studies/paper_values.hpp"

#include <cmath>

namespace cdpr::studies::paper {

std::optional<PlaneRange> fig12(const std::string& robot, core::Joint joint) {
  if (robot == "cdpr3" && joint == core::Joint::kSR) return PlaneRange{0.13, 0.21};
  if (robot == "cdpr4" && joint == core::Joint::kSR) return PlaneRange{0.09, 0.19};
  if (robot == "cdpr4" && joint == core::Joint::kDR) return PlaneRange{0.08, 0.035};
  return std::nullopt;  // CDPR3_DR: "minimum in an intermediate area", no number
}

std::optional<double> fig13_rv(const std::string& robot, core::Joint joint, double limit) {
  const bool at_005 = std::abs(limit - 0.05) < 1e-12;
  const bool at_015 = std::abs(limit - 0.15) < 1e-12;
  if (joint == core::Joint::kSR && at_005 && (robot == "cdpr3" || robot == "cdpr4")) return 0.0;
  if (robot == "cdpr3" && joint == core::Joint::kDR && at_005) return 0.59;
  if (robot == "cdpr4" && joint == core::Joint::kDR && at_005) return 0.45;
  if (robot == "cdpr3" && joint == core::Joint::kSR && at_015) return 0.54;
  if (robot == "cdpr4" && joint == core::Joint::kSR && at_015) return 0.72;
  if (robot == "cdpr3" && joint == core::Joint::kDR && at_015) return 0.75;
  if (robot == "cdpr4" && joint == core::Joint::kDR && at_015) return 0.79;
  return std::nullopt;
}

std::optional<double> path_length(const std::string& robot) {
  if (robot == "cdpr3") return 6.61;
  if (robot == "cdpr4") return 7.07;
  return std::nullopt;
}

}  // namespace cdpr::studies::paper
