// The robots the framework knows by name: the paper's CDPR3 and CDPR4 (MODEL.md §1, Table 1)
// and CoGiRo (MODEL.md §9).
#include <fmt/format.h>

#include <cmath>
#include <stdexcept>

#include "core/robot/robot.hpp"

namespace cdpr::core {

namespace {

Robot paper_robot(const std::string& name, std::vector<Vec3> pulleys) {
  Robot robot;  // Table 1: M, E, d_c, T_a and the pulley are Robot's defaults
  robot.name = name;
  robot.pulleys = std::move(pulleys);
  for (const Vec3& a : robot.pulleys) robot.winches.emplace_back(a.x(), a.y(), 0.0);
  return robot;
}

Robot cdpr3() {
  std::vector<Vec3> pulleys;
  const double radius = 5.0 / std::sqrt(3.0);  // circumradius of the 5 m triangle
  for (double degrees : {210.0, 330.0, 90.0}) {
    const double angle = degrees * M_PI / 180.0;
    pulleys.emplace_back(radius * std::cos(angle), radius * std::sin(angle), 5.0);
  }
  return paper_robot("cdpr3", std::move(pulleys));
}

// CoGiRo, the suspended prototype of LIRMM and Tecnalia (15 m x 11 m x 6 m, eight cables).
// The prototype's, as published by Berti, Merlet and Caricato (CableCon 2014): the exit
// points A_i and the platform anchors b_i. Assumptions of this preset, not the prototype's:
// the winches' exit points C_i on the floor below each A_i (the model's, MODEL.md §1), the
// platform mass M = 100 kg and its centre of mass 0.5 m above the reference point, the
// cables (E = 110 GPa, d_c = 6 mm, T_a = 4000 N) and the paper's SR pulley (h = 100 mm,
// r_p = 66.5 mm) on every cable.
Robot cogiro() {
  Robot robot;
  robot.name = "cogiro";
  robot.pulleys = {{-7.175, -5.244, 5.462}, {-7.316, -5.103, 5.472}, {-7.303, 5.236, 5.476}, {-7.161, 5.373, 5.485},
                   {7.182, 5.348, 5.488},   {7.323, 5.206, 5.499},   {7.302, -5.133, 5.489}, {7.161, -5.270, 5.497}};
  for (const Vec3& a : robot.pulleys) robot.winches.emplace_back(a.x(), a.y(), 0.0);
  robot.anchors = {{0.503, -0.493, 0.0}, {-0.510, 0.351, 0.998}, {-0.503, -0.270, 0.0}, {0.496, 0.356, 1.000},
                   {-0.503, 0.493, 0.0}, {0.500, -0.340, 0.999}, {0.502, 0.275, 0.0},   {-0.505, -0.346, 0.998}};
  robot.center_of_mass = Vec3(0.0, 0.0, 0.5);
  robot.platform_mass = 100.0;
  robot.cable = {110e9, 0.006, 4000.0};
  robot.pulley = {Joint::kSR, 0.100, 0.0665};
  return robot;
}

}  // namespace

const std::vector<std::string>& preset_names() {
  static const std::vector<std::string> names = {"cdpr3", "cdpr4", "cogiro"};
  return names;
}

Robot preset_robot(const std::string& name) {
  if (name == "cdpr4") return paper_robot("cdpr4", {{-2.5, -2.5, 5.0}, {2.5, -2.5, 5.0}, {2.5, 2.5, 5.0}, {-2.5, 2.5, 5.0}});
  if (name == "cdpr3") return cdpr3();
  if (name == "cogiro") return cogiro();
  throw std::invalid_argument(fmt::format("unknown robot preset \"{}\" (expected cdpr3, cdpr4 or cogiro)", name));
}

}  // namespace cdpr::core
