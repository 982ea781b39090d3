#include "core/cable_sets.hpp"


namespace cdpr::core {

std::vector<CableSet> candidate_sets(const Robot& robot, const Vec3& p_des) {
  std::vector<CableSet> sets;
  for_each_candidate_set(robot, p_des, [&](const CableSet& set) { sets.push_back(set); });
  return sets;
}

std::string set_label(const CableSet& set) {
  std::string label = "A";
  for (int i : set) label += std::to_string(i + 1);
  return label;
}

}  // namespace cdpr::core
