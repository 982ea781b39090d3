#include "studies/plan/plan.hpp"

namespace cdpr::studies {

std::string to_string(DesignType type) { return kDesignTypes.name(type); }

std::vector<std::string> Plan::value_names() const {
  std::vector<std::string> names;
  for (const PlanResponse& r : responses) {
    for (const std::string& name : r.value_names()) names.push_back(name);
  }
  return names;
}

bool Plan::needs_robot() const {
  for (const PlanFactor& f : factors) {
    if (!f.free()) return true;
  }
  for (const PlanResponse& r : responses) {
    if (r.needs().robot) return true;
  }
  return false;
}

bool Plan::needs_rw_c() const {
  for (const PlanResponse& r : responses) {
    if (r.needs().rw_c) return true;
  }
  return false;
}

bool Plan::needs_rw_max() const {
  for (const PlanResponse& r : responses) {
    if (r.needs().rw_c || r.needs().rw_max) return true;
  }
  return false;
}

}  // namespace cdpr::studies
