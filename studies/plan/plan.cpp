#include "studies/plan/plan.hpp"

#include <stdexcept>

namespace cdpr::studies {

std::string to_string(DesignType type) { return kDesignTypes.name(type); }

std::string to_string(ResponseKind kind) {
  switch (kind) {
    case ResponseKind::kGlobalIndex: return "global_index";
    case ResponseKind::kRwMaxVolume: return "rw_max_volume";
    case ResponseKind::kMaxError: return "max_error";
    case ResponseKind::kRV: return "r_v";
    case ResponseKind::kErrorsAt: return "errors_at";
    case ResponseKind::kMeanErrorAt: return "mean_error_at";
    case ResponseKind::kPathReach: return "path_reach";
    case ResponseKind::kExpression: return "expression";
  }
  throw std::logic_error("unknown response kind");
}

std::vector<std::string> PlanResponse::value_names() const {
  if (kind != ResponseKind::kErrorsAt) return {name};
  std::vector<std::string> names;
  for (std::size_t i = 0; i < at.size(); ++i) names.push_back(name + "[" + std::to_string(i + 1) + "]");
  return names;
}

bool Plan::needs_robot() const {
  for (const PlanFactor& f : factors) {
    if (!f.free()) return true;
  }
  for (const PlanResponse& r : responses) {
    if (r.kind != ResponseKind::kExpression) return true;
  }
  return false;
}

bool Plan::needs_rw_c() const {
  for (const PlanResponse& r : responses) {
    if (r.kind == ResponseKind::kGlobalIndex && r.region_rw_c) return true;
  }
  return false;
}

}  // namespace cdpr::studies
